/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::magneticModel

Description
    Run-time selectable magnetic forces and torques on the fibers. The pole
    forces are explicit in the motion system (they depend on positions and
    axes only); the uniform field's torque, stiff in strong fields, is
    linearised in the fiber's angular velocity through the axis it turns
    (fiberCore::axisLinearisation), so that it acts implicitly.
    update() gathers the step's sources (every fiber's poles and their
    images); addTo() adds one fiber's force and torque.

    \verbatim
        magnetic
        {
            type    magneticCharges;    // magneticCharges | none
        }
    \endverbatim

SourceFiles
    magneticModel.C

\*---------------------------------------------------------------------------*/

#ifndef magneticModel_H
#define magneticModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "fiberSubmodel.H"
#include "fiberMotionSystem.H"
#include "vector.H"
#include "FixedList.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberCloud;
class fiberParticle;

/*---------------------------------------------------------------------------*\
                        Class magneticModel Declaration
\*---------------------------------------------------------------------------*/

class magneticModel
:
    public fiberSubmodel
{
public:

    //- Runtime type information
    TypeName("magneticModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        magneticModel,
        dictionary,
        (const dictionary& dict, const fiberCloud& cloud),
        (dict, cloud)
    );


    // Constructors

        magneticModel(const dictionary& dict, const fiberCloud& cloud);

        //- Select from the dictionary's type
        static autoPtr<magneticModel> New
        (
            const dictionary& dict,
            const fiberCloud& cloud
        );


    //- Destructor
    virtual ~magneticModel() = default;


    // Member Functions

        //- The fibers' magnetisation [A/m]
        virtual scalar magnetisation() const = 0;

        //- Largest cloud step at which the field torque's relaxation
        //  K = mu0 M S l H0/(8 pi eta a^3 Y_C) stays monotone in the
        //  midpoint scheme: 2/K (implicit beyond it, but ringing)
        virtual scalar maxDeltaT() const = 0;

        //- Largest cloud step at which the pole forces, explicit, stay
        //  stable: the stiffest pole pair at the last update
        virtual scalar poleStepLimit() const = 0;

        //- The same for poles that meet, the stiffest a pair can be
        virtual scalar meetingPolesStepLimit() const = 0;

        //- The field torque's largest magnitude (at 45 degrees to the
        //  field); zero without it
        virtual scalar largestFieldTorque() const = 0;

        //- Gather the sources at a sub-step; fluidStep: the first of a
        //  fluid step, where the pairs held over the step are refreshed;
        //  the actions on all fibers or (subSteppingOnly) on those whose
        //  particles are subStepping() (every fiber is a source)
        virtual void update(bool fluidStep, bool subSteppingOnly) = 0;

        //- A fiber's own step limit at the last update that included it:
        //  of its stiffest pole pair summed at each sub-step, and of the
        //  field torque (GREAT: neither)
        virtual scalar stepLimit(const fiberParticle& p) const = 0;

        //- Log the step's pole-pole evaluations
        virtual void report() const = 0;

        //- Add a fiber's magnetic force and torque; the field torque at
        //  the axis the laws are evaluated at, moving with omega as
        //  axisMotion says
        virtual void addTo
        (
            const fiberParticle& p,
            const fiberCore::vector3& axis,
            const fiberCore::axisLinearisation& axisMotion,
            fiberCore::fiberMotionSystem& system
        ) const = 0;

        //- The field's torque on a fiber at an axis
        virtual fiberCore::vector3 fieldTorque
        (
            const fiberParticle& p,
            const fiberCore::vector3& axis
        ) const = 0;

        //- The forces of the bottom and the top wall on a fiber: of the
        //  wall images below and above the box
        virtual FixedList<vector, 2> wallForces
        (
            const fiberParticle& p
        ) const = 0;

        //- A fiber's magnetic moment [A m^2]
        virtual fiberCore::vector3 moment(const fiberParticle& p) const = 0;

        //- The fiber's share of the particle stress of the pole-pole
        //  forces: their virial over the centres' separations (those of
        //  the partners' periodic and wall images) and the couple of
        //  their torque about the centre
        virtual fiberCore::tensor3 pairStress
        (
            const fiberParticle& p
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
