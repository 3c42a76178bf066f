/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::submodelLaws

Description
    The cloud's submodels as the laws of one fiber's step
    (fiberCore::fiberLaws): hydrodynamics in the sampled flow, contacts,
    magnetic forces and the field torque, and the body force.

SourceFiles
    submodelLaws.C

\*---------------------------------------------------------------------------*/

#ifndef submodelLaws_H
#define submodelLaws_H

#include "fiberStep.H"
#include "spheroidDrag.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberParticle;
class hydrodynamicModel;
class contactModel;
class magneticModel;

/*---------------------------------------------------------------------------*\
                        Class submodelLaws Declaration
\*---------------------------------------------------------------------------*/

class submodelLaws
:
    public fiberCore::fiberLaws
{
    // Private Data

        const fiberParticle& p_;
        const fiberCore::fiberShape& shape_;
        const fiberCore::localFlow& flow_;
        const hydrodynamicModel& hydrodynamics_;
        const contactModel& contact_;
        const magneticModel& magnetic_;
        const fiberCore::vector3 bodyForce_;


public:

    // Constructors

        submodelLaws
        (
            const fiberParticle& p,
            const fiberCore::fiberShape& shape,
            const fiberCore::localFlow& flow,
            const hydrodynamicModel& hydrodynamics,
            const contactModel& contact,
            const magneticModel& magnetic,
            const fiberCore::vector3& bodyForce
        );


    // Member Functions

        virtual void addTo
        (
            fiberCore::fiberMotionSystem& system,
            const fiberCore::vector3& zLaw,
            const fiberCore::axisLinearisation& axisMotion,
            double frictionScale
        ) const;

        virtual double frictionRatio
        (
            const fiberCore::vector3& v,
            const fiberCore::vector3& omega
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
