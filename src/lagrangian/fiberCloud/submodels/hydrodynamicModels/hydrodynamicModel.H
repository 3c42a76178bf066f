/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::hydrodynamicModel

Description
    Run-time selectable hydrodynamic force and torque on a fiber from the
    fluid sampled at its centre. The law must be linear in the fiber's
    velocities, so that it enters the implicit motion system; the same
    force and torque, reversed, are what two-way coupling gives the fluid.

    Selected by fiberCloudProperties:
    \verbatim
        hydrodynamics
        {
            type    spheroid;   // spheroid | none
        }
    \endverbatim

SourceFiles
    hydrodynamicModel.C

\*---------------------------------------------------------------------------*/

#ifndef hydrodynamicModel_H
#define hydrodynamicModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "fiberSubmodel.H"
#include "spheroidDrag.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberCloud;

/*---------------------------------------------------------------------------*\
                      Class hydrodynamicModel Declaration
\*---------------------------------------------------------------------------*/

class hydrodynamicModel
:
    public fiberSubmodel
{
public:

    //- Runtime type information
    TypeName("hydrodynamicModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        hydrodynamicModel,
        dictionary,
        (const dictionary& dict, const fiberCloud& cloud),
        (dict, cloud)
    );


    // Constructors

        hydrodynamicModel(const dictionary& dict, const fiberCloud& cloud);

        //- Select from the dictionary's type
        static autoPtr<hydrodynamicModel> New
        (
            const dictionary& dict,
            const fiberCloud& cloud
        );


    //- Destructor
    virtual ~hydrodynamicModel() = default;


    // Member Functions

        //- Whether the fluid acts on the fibers at all
        virtual bool active() const = 0;

        //- Add the force and torque, implicit in the fiber's velocities
        virtual void addTo
        (
            const fiberCore::fiberShape& shape,
            const fiberCore::vector3& axis,
            const fiberCore::localFlow& flow,
            fiberCore::fiberMotionSystem& system
        ) const = 0;

        //- Translational resistance: the force's change with the fluid
        //  velocity at the centre (zero without hydrodynamics)
        virtual fiberCore::tensor3 translationalDrag
        (
            const fiberCore::fiberShape& shape,
            const fiberCore::vector3& axis
        ) const = 0;

        //- Force and torque on the fiber at the solved velocities
        virtual void forceAndTorque
        (
            const fiberCore::fiberShape& shape,
            const fiberCore::vector3& axis,
            const fiberCore::localFlow& flow,
            const fiberCore::vector3& v,
            const fiberCore::vector3& omega,
            fiberCore::vector3& F,
            fiberCore::vector3& T
        ) const = 0;

        //- Stresslet of the fiber turning at omega (zero without
        //  hydrodynamics)
        virtual fiberCore::tensor3 stresslet
        (
            const fiberCore::fiberShape& shape,
            const fiberCore::vector3& axis,
            const fiberCore::localFlow& flow,
            const fiberCore::vector3& omega
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
