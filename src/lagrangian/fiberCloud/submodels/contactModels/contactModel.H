/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::contactModel

Description
    Run-time selectable contacts of the fibers with each other and with the
    walls. update() collects, before the fibers are solved, the old states
    of every fiber a local fiber can touch (on this processor or, through a
    halo, on others, across cyclic faces); addTo() then puts one fiber's
    contacts into its implicit motion system.

    \verbatim
        contact
        {
            type    roughContact;   // roughContact | none
        }
    \endverbatim

SourceFiles
    contactModel.C

\*---------------------------------------------------------------------------*/

#ifndef contactModel_H
#define contactModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "fiberSubmodel.H"
#include "fiberMotionSystem.H"
#include "HashSet.H"
#include "vector.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberCloud;
class fiberParticle;

/*---------------------------------------------------------------------------*\
                         Class contactModel Declaration
\*---------------------------------------------------------------------------*/

//- What a fiber's contacts give it: its share of the particle stress
//  (fiberContact.H), the forces of the bottom and the top wall, and the sum
//  of the other fibers' forces
struct contactAction
{
    fiberCore::tensor3 stress;
    FixedList<vector, 2> wallForces;
    vector pairForce;
};


class contactModel
:
    public fiberSubmodel
{
public:

    //- Runtime type information
    TypeName("contactModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        contactModel,
        dictionary,
        (const dictionary& dict, const fiberCloud& cloud),
        (dict, cloud)
    );


    // Constructors

        contactModel(const dictionary& dict, const fiberCloud& cloud);

        //- Select from the dictionary's type
        static autoPtr<contactModel> New
        (
            const dictionary& dict,
            const fiberCloud& cloud
        );


    //- Destructor
    virtual ~contactModel() = default;


    // Member Functions

        //- Whether the walls are handled here (else the cloud keeps fiber
        //  ends off them geometrically)
        virtual bool walls() const = 0;

        //- The largest cloud time step the contact stiffness allows
        virtual scalar maxDeltaT() const = 0;

        //- Collect the neighbours' old states for this (sub)step, for the
        //  contacts of all fibers or (subSteppingOnly) of those whose
        //  particles are subStepping() (every fiber is a neighbour)
        virtual void update(bool subSteppingOnly) = 0;

        //- A fiber's own step limit at the last update that included it:
        //  its contacts', and a lone contact's where one may form within
        //  the fluid step (GREAT: neither)
        virtual scalar stepLimit(const fiberParticle& p) const = 0;

        //- Add a fiber's contacts to its motion system, their friction
        //  resistances times frictionScale
        virtual void addTo
        (
            const fiberParticle& p,
            fiberCore::fiberMotionSystem& system,
            const scalar frictionScale = 1
        ) const = 0;

        //- Largest friction force over mu |F_n| among the contacts of the
        //  last addTo, at the fiber's solved velocities (0 without)
        virtual scalar frictionRatio
        (
            const fiberCore::vector3& v,
            const fiberCore::vector3& omega
        ) const = 0;

        //- What the contacts of the last addTo give the fiber at its
        //  solved velocities
        virtual contactAction action
        (
            const fiberCore::vector3& v,
            const fiberCore::vector3& omega
        ) const = 0;

        //- Write the step's contact statistics
        virtual void report() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
