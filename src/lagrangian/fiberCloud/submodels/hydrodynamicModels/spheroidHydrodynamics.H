/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::hydrodynamicModels::spheroidHydrodynamics

Description
    Resistance of the fiber's equivalent prolate spheroid (Cox) in the
    locally linear flow at its centre: drag, rotational drag and the strain
    torque that drives Jeffery orbits (fiberCore::spheroidDrag), with the
    carrier fluid's dynamic viscosity.

SourceFiles
    spheroidHydrodynamics.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidHydrodynamics_H
#define spheroidHydrodynamics_H

#include "hydrodynamicModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace hydrodynamicModels
{

/*---------------------------------------------------------------------------*\
                    Class spheroidHydrodynamics Declaration
\*---------------------------------------------------------------------------*/

class spheroidHydrodynamics
:
    public hydrodynamicModel
{
public:

    //- Runtime type information
    TypeName("spheroid");


    // Constructors

        spheroidHydrodynamics(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual bool active() const
        {
            return true;
        }

        virtual void addTo
        (
            const fiberCore::fiberShape& shape,
            const fiberCore::vector3& axis,
            const fiberCore::localFlow& flow,
            fiberCore::fiberMotionSystem& system
        ) const;

        virtual fiberCore::tensor3 translationalDrag
        (
            const fiberCore::fiberShape& shape,
            const fiberCore::vector3& axis
        ) const;

        virtual void forceAndTorque
        (
            const fiberCore::fiberShape& shape,
            const fiberCore::vector3& axis,
            const fiberCore::localFlow& flow,
            const fiberCore::vector3& v,
            const fiberCore::vector3& omega,
            fiberCore::vector3& F,
            fiberCore::vector3& T
        ) const;

        virtual fiberCore::tensor3 stresslet
        (
            const fiberCore::fiberShape& shape,
            const fiberCore::vector3& axis,
            const fiberCore::localFlow& flow,
            const fiberCore::vector3& omega
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace hydrodynamicModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
