/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::magneticModels::magneticChargeModel

Description
    Magnetic Coulomb charges at the fiber ends (fiberCore::magneticCharges)
    in the uniform field H0 e_H: pole-pole forces and their torques between
    all fibers, each seeing the others (and its own copies) through the
    minimum image plus shells of periodic copies chosen relative to itself;
    ferromagnetic-wall images; the uniform field's torque as a switch;
    direct summation, or a cut-off radius with a cell list.

    \verbatim
        magnetic
        {
            type            magneticCharges;
            H0              2e4;            // field strength [A/m]
            direction       (0 0 1);        // e_H
            magnetisation
            {
                type        linear;         // constant (M) | linear |
                                            // saturating (+ saturation)
                susceptibility 1000;        // chi
                saturation  1.7e6;          // M_s [A/m], saturating only
            }
            fieldTorque     true;           // mu0 q l z x H0 e_H
            periodicShells  1;              // copies beyond the minimum image
            wallImages      true;           // needs the field along z
            reflections     1;              // images up to 2k+1 reflections
            cutoff          0;              // radius [m]; 0: all
            checkCutoff     false;          // also sum directly, log the
                                            // cut-off's force error
        }
    \endverbatim

SourceFiles
    magneticChargeModel.C

\*---------------------------------------------------------------------------*/

#ifndef magneticChargeModel_H
#define magneticChargeModel_H

#include "magneticModel.H"
#include "magneticCharges.H"
#include "periodicBins.H"
#include "vector.H"
#include "HashTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace magneticModels
{

/*---------------------------------------------------------------------------*\
                     Class magneticChargeModel Declaration
\*---------------------------------------------------------------------------*/

class magneticChargeModel
:
    public magneticModel
{
    // Private Data

        scalar H0_;
        vector direction_;
        scalar M_;
        bool fieldTorque_;
        label shells_;
        bool wallImages_;
        label reflections_;
        scalar cutoff_;
        bool checkCutoff_;

        //- Every fiber: id, centre, axis, length, diameter
        List<FixedList<scalar, 9>> fibers_;

        //- Every fiber's poles and their wall images, relative to its centre
        std::vector<std::vector<fiberCore::magneticPole>> sources_;

        //- Cell list over all fibers, for a cut-off below half the box
        autoPtr<fiberCore::periodicBins> bins_;

        //- The pole forces and torques on the local fibers, by id
        HashTable<FixedList<vector, 2>, label, Hash<label>> forces_;


    // Private Member Functions

        //- Read the magnetisation law and evaluate it at H0
        scalar readMagnetisation(const dictionary& dict) const;

        //- Fiber j's poles and their wall images, relative to its centre
        std::vector<fiberCore::magneticPole> sourcesOf
        (
            const FixedList<scalar, 9>& j
        ) const;

        //- Force and torque on a local fiber from all sources (within the
        //  cut-off, if asked)
        FixedList<vector, 2> poleForces
        (
            const fiberParticle& p,
            const bool useCutoff
        ) const;


public:

    //- Runtime type information
    TypeName("magneticCharges");


    // Constructors

        magneticChargeModel(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual scalar magnetisation() const
        {
            return M_;
        }

        virtual scalar maxDeltaT() const;

        virtual void update();

        virtual void addTo
        (
            const fiberParticle& p,
            const fiberCore::vector3& axis,
            const fiberCore::axisLinearisation& axisMotion,
            fiberCore::fiberMotionSystem& system
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace magneticModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
