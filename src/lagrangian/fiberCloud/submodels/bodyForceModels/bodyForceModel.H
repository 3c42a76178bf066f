/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::bodyForceModel

Description
    Run-time selectable body force on each fiber, explicit in the motion
    system (it does not depend on the fiber's velocities).

    \verbatim
        bodyForce
        {
            type    buoyantGravity;     // buoyantGravity | none
            g       (0 0 -9.81);
        }
    \endverbatim

SourceFiles
    bodyForceModel.C

\*---------------------------------------------------------------------------*/

#ifndef bodyForceModel_H
#define bodyForceModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "fiberSubmodel.H"
#include "fiberMotionSystem.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberCloud;

/*---------------------------------------------------------------------------*\
                        Class bodyForceModel Declaration
\*---------------------------------------------------------------------------*/

class bodyForceModel
:
    public fiberSubmodel
{
public:

    //- Runtime type information
    TypeName("bodyForceModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        bodyForceModel,
        dictionary,
        (const dictionary& dict, const fiberCloud& cloud),
        (dict, cloud)
    );


    // Constructors

        bodyForceModel(const dictionary& dict, const fiberCloud& cloud);

        //- Select from the dictionary's type
        static autoPtr<bodyForceModel> New
        (
            const dictionary& dict,
            const fiberCloud& cloud
        );


    //- Destructor
    virtual ~bodyForceModel() = default;


    // Member Functions

        //- The force on a fiber of this shape
        virtual fiberCore::vector3 force
        (
            const fiberCore::fiberShape& shape
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
