/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::magneticModels::noMagnetic

Description
    Unmagnetised fibers.

SourceFiles
    noMagnetic.C

\*---------------------------------------------------------------------------*/

#ifndef noMagnetic_H
#define noMagnetic_H

#include "magneticModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace magneticModels
{

/*---------------------------------------------------------------------------*\
                          Class noMagnetic Declaration
\*---------------------------------------------------------------------------*/

class noMagnetic
:
    public magneticModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noMagnetic(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual scalar magnetisation() const
        {
            return 0;
        }

        virtual scalar maxDeltaT() const
        {
            return GREAT;
        }

        virtual scalar poleStepLimit() const
        {
            return GREAT;
        }

        virtual scalar meetingPolesStepLimit() const
        {
            return GREAT;
        }

        virtual scalar largestFieldTorque() const
        {
            return 0;
        }

        virtual void update(bool, bool)
        {}

        virtual scalar stepLimit(const fiberParticle&) const
        {
            return GREAT;
        }

        virtual void report() const
        {}

        virtual void addTo
        (
            const fiberParticle&,
            const fiberCore::vector3&,
            const fiberCore::axisLinearisation&,
            fiberCore::fiberMotionSystem&
        ) const
        {}

        virtual fiberCore::vector3 fieldTorque
        (
            const fiberParticle&,
            const fiberCore::vector3&
        ) const
        {
            return fiberCore::vector3::Zero();
        }

        virtual fiberCore::vector3 moment(const fiberParticle&) const
        {
            return fiberCore::vector3::Zero();
        }

        virtual FixedList<vector, 2> wallForces(const fiberParticle&) const
        {
            return FixedList<vector, 2>(Zero);
        }

        virtual fiberCore::tensor3 pairStress(const fiberParticle&) const
        {
            return fiberCore::tensor3::Zero();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace magneticModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
