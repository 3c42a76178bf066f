/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::hydrodynamicModels::noHydrodynamics

Description
    No hydrodynamic force or torque: fibers move by inertia and the other
    forces only (needs particle inertia).

SourceFiles
    noHydrodynamics.C

\*---------------------------------------------------------------------------*/

#ifndef noHydrodynamics_H
#define noHydrodynamics_H

#include "hydrodynamicModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace hydrodynamicModels
{

/*---------------------------------------------------------------------------*\
                       Class noHydrodynamics Declaration
\*---------------------------------------------------------------------------*/

class noHydrodynamics
:
    public hydrodynamicModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noHydrodynamics(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        virtual void addTo
        (
            const fiberCore::fiberShape&,
            const fiberCore::vector3&,
            const fiberCore::localFlow&,
            fiberCore::fiberMotionSystem&
        ) const
        {}

        virtual fiberCore::tensor3 translationalDrag
        (
            const fiberCore::fiberShape&,
            const fiberCore::vector3&
        ) const
        {
            return fiberCore::tensor3::Zero();
        }

        virtual void forceAndTorque
        (
            const fiberCore::fiberShape&,
            const fiberCore::vector3&,
            const fiberCore::localFlow&,
            const fiberCore::vector3&,
            const fiberCore::vector3&,
            fiberCore::vector3& F,
            fiberCore::vector3& T
        ) const
        {
            F.setZero();
            T.setZero();
        }

        virtual fiberCore::tensor3 stresslet
        (
            const fiberCore::fiberShape&,
            const fiberCore::vector3&,
            const fiberCore::localFlow&,
            const fiberCore::vector3&
        ) const
        {
            return fiberCore::tensor3::Zero();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace hydrodynamicModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
