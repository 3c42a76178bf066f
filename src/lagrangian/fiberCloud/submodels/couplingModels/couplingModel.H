/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::couplingModel

Description
    Run-time selectable momentum coupling from the fibers back to the fluid:
    each fiber's hydrodynamic force F and torque T are given to the fluid
    reversed, as a kinematic momentum source (force over density and cell
    volume) for the momentum equation.

    The exchange is linearly implicit in the fluid velocity: each fiber
    also reports its held drag (fiberCore::fiberMotionSystem::heldDrag, the
    part of its drag law it does not follow), spread over its centre's
    cells as a drag rate K [1/s]; the fluid then takes the source
    S + K (U_old - U), U at the new time. The added term vanishes in steady
    flow and keeps a fiber held by a wall, a contact or its inertia from
    overdriving the cells it samples (the explicit exchange diverges once
    K dt exceeds about one).

    \verbatim
        coupling
        {
            type    twoWay;     // twoWay | oneWay
        }
    \endverbatim

SourceFiles
    couplingModel.C

\*---------------------------------------------------------------------------*/

#ifndef couplingModel_H
#define couplingModel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "fiberSubmodel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberCloud;

/*---------------------------------------------------------------------------*\
                         Class couplingModel Declaration
\*---------------------------------------------------------------------------*/

class couplingModel
:
    public fiberSubmodel
{
public:

    //- Runtime type information
    TypeName("couplingModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        couplingModel,
        dictionary,
        (const dictionary& dict, const fiberCloud& cloud),
        (dict, cloud)
    );


    // Constructors

        couplingModel(const dictionary& dict, const fiberCloud& cloud);

        //- Select from the dictionary's type
        static autoPtr<couplingModel> New
        (
            const dictionary& dict,
            const fiberCloud& cloud
        );


    //- Destructor
    virtual ~couplingModel() = default;


    // Member Functions

        //- IOobject of a coupling field on the cells (not read or written)
        static IOobject cellFieldIO(const fvMesh& mesh, const word& name)
        {
            return IOobject(name, mesh.time().timeName(), mesh);
        }

        //- Whether deposit gives the fluid the fibers' stresslets
        virtual bool takesStresslet() const = 0;

        //- Start a time step with nothing deposited
        virtual void clear() = 0;

        //- Give the fluid -F, -T and (if asked) the first moment -S of a
        //  fiber (centre, axis, diameter) of hydrodynamic force F, torque
        //  T and stresslet S, with the fiber's held drag [kg/s]
        virtual void deposit
        (
            const vector& centre,
            const vector& axis,
            const scalar diameter,
            const vector& F,
            const vector& T,
            const tensor& S,
            const scalar heldDrag
        ) = 0;

        //- Complete the time step's deposition (parallel exchange)
        virtual void finish() = 0;

        //- Kinematic momentum source for the fluid [m/s^2]
        virtual const volVectorField::Internal& momentumSource() const = 0;

        //- Drag rate K [1/s] of the fibers on the fluid, taken implicitly
        virtual const volScalarField::Internal& dragRate() const = 0;

        //- Totals given to the fluid this step, on all processors: force,
        //  and torque about the origin (unwrapped across cyclic faces)
        virtual vector forceToFluid() const = 0;
        virtual vector torqueToFluid() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
