/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::couplingModels::twoWayCoupling

Description
    Two-way coupling: each fiber gives the fluid -F at its centre and its
    torque -T as a pure couple, two orthogonal force pairs of arm D
    (fiberCore::torquePairs) whose moment is exactly -T and whose first
    moment has no symmetric part (one pair, the paper's, would add a
    stresslet as large as the couple), and with
    'stresslet true' its stresslet S as three force dipoles of arm D along
    S's principal axes, whose first moment is -S (fiberCore::
    stressletDipoles): without them a force- and torque-free fiber gives
    the fluid nothing, and the walls do not see its stresslet. Point
    forces go to the cells with the shear box's cloud-in-cell kernel
    (fiberCore::boxKernel): weights that sum to one and keep first
    moments, also next to the walls, so the fluid receives to round-off
    the total force and torque the fibers received. Contributions to cells
    on other processors are sent to them.

SourceFiles
    twoWayCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef twoWayCoupling_H
#define twoWayCoupling_H

#include "couplingModel.H"
#include "boxKernel.H"
#include "Map.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace couplingModels
{

/*---------------------------------------------------------------------------*\
                        Class twoWayCoupling Declaration
\*---------------------------------------------------------------------------*/

class twoWayCoupling
:
    public couplingModel
{
    // Private Data

        fiberCore::boxKernel kernel_;

        //- Whether the fibers' stresslets go to the fluid too
        bool stresslet_;

        //- Accumulated force per cell, then the kinematic source
        volVectorField::Internal source_;

        //- Accumulated held drag per cell, then the drag rate
        volScalarField::Internal dragRate_;

        //- Forces and held drags for cells of other processors, summed
        //  by the local cell there
        List<Map<vector>> remote_;
        List<Map<scalar>> remoteDrag_;

        //- Totals given to the fluid: force, torque about the origin
        vector force_;
        vector torque_;


    // Private Member Functions

        //- Spread a point force, and a held drag, over the cells
        void addPointForce
        (
            const vector& p,
            const vector& f,
            const scalar heldDrag
        );


public:

    //- Runtime type information
    TypeName("twoWay");


    // Constructors

        twoWayCoupling(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual bool takesStresslet() const
        {
            return stresslet_;
        }

        virtual void clear();

        virtual void deposit
        (
            const vector& centre,
            const vector& axis,
            const scalar diameter,
            const vector& F,
            const vector& T,
            const tensor& S,
            const scalar heldDrag
        );

        virtual void finish();

        virtual const volVectorField::Internal& momentumSource() const
        {
            return source_;
        }

        virtual const volScalarField::Internal& dragRate() const
        {
            return dragRate_;
        }

        virtual vector forceToFluid() const
        {
            return force_;
        }

        virtual vector torqueToFluid() const
        {
            return torque_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace couplingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
