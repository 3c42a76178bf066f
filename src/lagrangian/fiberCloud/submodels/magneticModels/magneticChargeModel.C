/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "magneticChargeModel.H"
#include "fiberCloud.H"
#include "eigenConversion.H"
#include "spheroidDrag.H"
#include "fiberContact.H"
#include "spheroidStresslet.H"
#include "dictionaryKeys.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace magneticModels
{
    defineTypeNameAndDebug(magneticChargeModel, 0);
    addToRunTimeSelectionTable(magneticModel, magneticChargeModel, dictionary);
}
}


const Foam::Enum
<
    Foam::magneticModels::magneticChargeModel::magnetisationLaw
>
Foam::magneticModels::magneticChargeModel::magnetisationLawNames
({
    { magnetisationLaw::constant, "constant" },
    { magnetisationLaw::linear, "linear" },
    { magnetisationLaw::saturating, "saturating" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::magneticModels::magneticChargeModel::readMagnetisation
(
    const dictionary& dict
) const
{
    const dictionary& law = dict.subDict("magnetisation");
    const magnetisationLaw type = magnetisationLawNames.get("type", law);
    if (type == magnetisationLaw::constant)
    {
        const scalar M = law.get<scalar>("M");
        if (M < 0)
        {
            FatalIOErrorInFunction(law)
                << "M " << M << " must not be negative: the charges' signs"
                << " follow the field direction (+q at the end along it)"
                << exit(FatalIOError);
        }
        return M;
    }
    const bool saturating = type == magnetisationLaw::saturating;
    const scalar chi = law.get<scalar>("susceptibility");
    const scalar Ms = saturating ? law.get<scalar>("saturation") : 0;
    if (chi <= 0 || (saturating && Ms <= 0))
    {
        FatalIOErrorInFunction(law)
            << "susceptibility and saturation must be positive"
            << exit(FatalIOError);
    }
    return fiberCore::magneticCharges::linearMagnetisation
    (
        chi, H0_, cloud_.fiberLength()/cloud_.fiberDiameter(), Ms
    );
}


std::vector<Foam::magneticModels::magneticChargeModel::chargeSource>
Foam::magneticModels::magneticChargeModel::sourcesOf
(
    const fiberCore::vector3& c,
    const fiberCore::vector3& axis,
    const scalar length,
    const scalar diameter,
    const bool real
) const
{
    const scalar zMin = cloud_.box().zMin(), zMax = cloud_.box().zMax();

    // The images of the centre, in the order of each pole's images, are
    // the centres of the image fibers
    std::vector<fiberCore::magneticPole> centres;
    if (wallImages_)
    {
        fiberCore::magneticCharges::addWallImages
        (
            fiberCore::magneticPole{c, 1}, zMin, zMax, reflections_, centres
        );
    }

    std::vector<chargeSource> sources;
    for
    (
        const fiberCore::magneticPole& pole
      : fiberCore::magneticCharges::poles
        (
            c, axis, length, diameter, M_, toEigen(direction_)
        )
    )
    {
        if (real)
        {
            sources.push_back
            (
                {{pole.position - c, pole.charge}, fiberCore::vector3::Zero()}
            );
        }
        if (!wallImages_)
        {
            continue;
        }
        std::vector<fiberCore::magneticPole> poleImages;
        fiberCore::magneticCharges::addWallImages
        (
            pole, zMin, zMax, reflections_, poleImages
        );
        for (std::size_t k = 0; k < poleImages.size(); ++k)
        {
            sources.push_back
            (
                {
                    {poleImages[k].position - c, poleImages[k].charge},
                    centres[k].position - c
                }
            );
        }
    }
    return sources;
}


Foam::magneticModels::magneticChargeModel::poleAction
Foam::magneticModels::magneticChargeModel::poleForces
(
    const fiberParticle& p,
    const bool useCutoff
) const
{
    const fiberCore::vector3 ci(toEigen(p.position()));
    const vector& L = cloud_.box().L();
    const auto poles = fiberCore::magneticCharges::poles
    (
        ci, toEigen(p.axis()), p.length(), p.diameter(), M_,
        toEigen(direction_)
    );

    // Each source's force on both poles, and its virial: a pair of fibers
    // shares it over half the separation of their centres; an image's
    // force acts between the fiber and the wall beyond which the image
    // lies, over the fiber's distance from that wall (as a wall contact's)
    fiberCore::vector3 F(fiberCore::vector3::Zero());
    fiberCore::vector3 T(fiberCore::vector3::Zero());
    fiberCore::tensor3 W(fiberCore::tensor3::Zero());
    FixedList<vector, 2> wallForces(Zero);
    scalar stiffness = 0;
    const scalar radius = 0.5*p.diameter();
    const scalar zMin = cloud_.box().zMin(), zMax = cloud_.box().zMax();
    auto addSources = [&]
    (
        const std::vector<chargeSource>& sources,
        const fiberCore::vector3& c
    )
    {
        for (const chargeSource& b : sources)
        {
            const fiberCore::magneticPole charge
            {
                c + b.pole.position, b.pole.charge
            };
            fiberCore::vector3 Fb(fiberCore::vector3::Zero());
            for (const fiberCore::magneticPole& a : poles)
            {
                const fiberCore::vector3 Fab
                (
                    fiberCore::magneticCharges::coulomb(a, charge, radius)
                );
                Fb += Fab;
                T += (a.position - ci).cross(Fab);
                stiffness = max
                (
                    stiffness,
                    fiberCore::magneticCharges::pairStiffness
                    (
                        a, charge, radius
                    )
                );
            }
            F += Fb;
            const scalar z = charge.position(2);
            if (z < zMin || z > zMax)
            {
                wallForces[z > zMax] += toFoam(Fb);
                const scalar wall = z > zMax ? zMax : zMin;
                W += fiberCore::pairVirial
                (
                    fiberCore::vector3(0, 0, ci(2) - wall), Fb
                );
            }
            else
            {
                W += fiberCore::pairVirial(0.5*(ci - c - b.owner), Fb);
            }
        }
    };
    auto minimumImage = [&](const label j)
    {
        Eigen::Vector3d d
        (
            fibers_[j][1] - ci(0), fibers_[j][2] - ci(1), fibers_[j][3] - ci(2)
        );
        d(0) -= L.x()*std::round(d(0)/L.x());
        d(1) -= L.y()*std::round(d(1)/L.y());
        return d;
    };

    const scalar cutoff = useCutoff ? cutoff_ : 0;
    if (useCutoff && bins_.valid())
    {
        for (const int j : bins_->neighbours(ci))
        {
            const Eigen::Vector3d d(minimumImage(j));
            if (label(fibers_[j][0]) != p.id() && d.norm() <= cutoff_)
            {
                addSources(sources_[j], ci + d);
            }
        }
    }
    else
    {
        forAll(fibers_, j)
        {
            const Eigen::Vector3d d(minimumImage(j));
            const bool self = label(fibers_[j][0]) == p.id();
            for (label nx = -shells_; nx <= shells_; ++nx)
            {
                for (label ny = -shells_; ny <= shells_; ++ny)
                {
                    const Eigen::Vector3d dn
                    (
                        d + Eigen::Vector3d(nx*L.x(), ny*L.y(), 0)
                    );
                    if
                    (
                        !(self && nx == 0 && ny == 0)
                     && (cutoff == 0 || dn.norm() <= cutoff)
                    )
                    {
                        addSources(sources_[j], ci + dn);
                    }
                }
            }
        }
    }

    // The fiber's own wall images (its real poles excluded)
    if (wallImages_)
    {
        addSources
        (
            sourcesOf(ci, toEigen(p.axis()), p.length(), p.diameter(), false),
            ci
        );
    }

    return poleAction
    {
        toFoam(F), toFoam(T), W + fiberCore::coupleStress(T), wallForces,
        stiffness
    };
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::magneticModels::magneticChargeModel::magneticChargeModel
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    magneticModel(dict, cloud),
    shape_
    (
        cloud.fiberLength(), cloud.fiberDiameter(), cloud.fiberDensity()
    ),
    H0_(dict.get<scalar>("H0")),
    direction_(dict.get<vector>("direction")),
    M_(0),
    fieldTorque_(dict.get<bool>("fieldTorque")),
    shells_(dict.get<label>("periodicShells")),
    wallImages_(dict.get<bool>("wallImages")),
    reflections_(dict.getOrDefault<label>("reflections", 1)),
    cutoff_(dict.getOrDefault<scalar>("cutoff", 0)),
    checkCutoff_(dict.getOrDefault<bool>("checkCutoff", false)),
    stiffestPair_(0)
{
    if (mag(direction_) == 0 || H0_ < 0 || shells_ < 0 || reflections_ < 0
     || cutoff_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "direction must be non-zero; H0, periodicShells, reflections"
            << " and cutoff not negative" << exit(FatalIOError);
    }
    direction_ /= mag(direction_);
    if (wallImages_ && mag(direction_ ^ vector(0, 0, 1)) > 1e-9)
    {
        FatalIOErrorInFunction(dict)
            << "wallImages true models walls of infinite permeability, which"
            << " is consistent only with a field normal to them: direction "
            << direction_ << " has a part along the walls; set direction"
            << " (0 0 1) or wallImages false" << exit(FatalIOError);
    }
    warnUnknownKeys
    (
        dict,
        {
            "type", "H0", "direction", "magnetisation", "fieldTorque",
            "periodicShells", "wallImages", "reflections", "cutoff",
            "checkCutoff"
        }
    );
    M_ = readMagnetisation(dict);
    Info<< "    magnetisation M = " << M_ << " A/m at H0 = " << H0_ << " A/m"
        << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::magneticModels::magneticChargeModel::update()
{
    List<List<FixedList<scalar, 9>>> procFibers(Pstream::nProcs());
    List<FixedList<scalar, 9>>& mine = procFibers[Pstream::myProcNo()];
    mine.setSize(cloud_.size());
    label i = 0;
    for (const fiberParticle& p : cloud_)
    {
        const vector c(p.position());
        mine[i++] = FixedList<scalar, 9>
        ({
            scalar(p.id()), c.x(), c.y(), c.z(), p.axis().x(), p.axis().y(),
            p.axis().z(), p.length(), p.diameter()
        });
    }
    Pstream::gatherList(procFibers);
    Pstream::scatterList(procFibers);
    fibers_ = ListListOps::combine<List<FixedList<scalar, 9>>>
    (
        procFibers, accessOp<List<FixedList<scalar, 9>>>()
    );

    sources_.clear();
    for (const FixedList<scalar, 9>& j : fibers_)
    {
        sources_.push_back
        (
            sourcesOf
            (
                fiberCore::vector3(j[1], j[2], j[3]),
                fiberCore::vector3(j[4], j[5], j[6]), j[7], j[8], true
            )
        );
    }

    const vector& L = cloud_.box().L();
    bins_.clear();
    if (cutoff_ > 0 && cutoff_ < 0.5*min(L.x(), L.y()))
    {
        bins_.reset
        (
            new fiberCore::periodicBins
            (
                toEigen(cloud_.box().origin()), toEigen(L), cutoff_,
                {true, true, false}
            )
        );
        forAll(fibers_, j)
        {
            bins_->insert
            (
                j, Eigen::Vector3d(fibers_[j][1], fibers_[j][2], fibers_[j][3])
            );
        }
    }

    forces_.clear();
    stiffestPair_ = 0;
    scalar error = 0, scale = 0;
    for (const fiberParticle& p : cloud_)
    {
        const poleAction action(poleForces(p, true));
        stiffestPair_ = max(stiffestPair_, action.stiffness);
        forces_.insert(p.id(), action);
        if (checkCutoff_ && cutoff_ > 0)
        {
            const vector direct(poleForces(p, false).force);
            error = max(error, mag(forces_[p.id()].force - direct));
            scale = max(scale, mag(direct));
        }
    }
    reduce(stiffestPair_, maxOp<scalar>());
    if (checkCutoff_ && cutoff_ > 0)
    {
        Info<< "magnetic: cut-off " << cutoff_ << " m, force error "
            << returnReduce(error, maxOp<scalar>())
              /max(returnReduce(scale, maxOp<scalar>()), VSMALL)
            << " of the largest direct force" << endl;
    }
}


Foam::scalar Foam::magneticModels::magneticChargeModel::stepLimitOfPairs
(
    const scalar stiffness
) const
{
    if (stiffness <= 0)
    {
        return GREAT;
    }
    return fiberCore::loneContactStepLimit
    (
        shape_, cloud_.fluidViscosity(), stiffness, cloud_.particleInertia()
    );
}


Foam::scalar Foam::magneticModels::magneticChargeModel::poleStepLimit() const
{
    return stepLimitOfPairs(stiffestPair_);
}


Foam::scalar
Foam::magneticModels::magneticChargeModel::meetingPolesStepLimit() const
{
    // Two fibers' poles of charge M S in one place, each a ball of the
    // fiber's radius R: (mu0/4 pi) (M S)^2/R^3
    const scalar R = 0.5*shape_.diameter();
    const scalar q = M_*M_PI*sqr(R);
    return stepLimitOfPairs
    (
        fiberCore::magneticCharges::pairStiffness
        (
            {fiberCore::vector3::Zero(), q}, {fiberCore::vector3::Zero(), q},
            R
        )
    );
}


Foam::scalar
Foam::magneticModels::magneticChargeModel::largestFieldTorque() const
{
    return fieldTorque_
      ? 0.5*fiberCore::magneticCharges::fieldTorqueScale
        (
            shape_.length(), shape_.diameter(), M_, H0_
        )
      : 0;
}


Foam::scalar Foam::magneticModels::magneticChargeModel::maxDeltaT() const
{
    if (!fieldTorque_ || M_*H0_ == 0)
    {
        return GREAT;
    }
    // The field torque's stiffness mu0 M S l H0 over the rotational drag
    // across the axis
    const scalar stiffness = fiberCore::magneticCharges::fieldTorqueScale
    (
        shape_.length(), shape_.diameter(), M_, H0_
    );
    const fiberCore::vector3 z(0, 0, 1), across(1, 0, 0);
    const scalar drag = across.dot
    (
        fiberCore::spheroidDrag(shape_, cloud_.fluidViscosity())
       .rotation(z)*across
    );
    return 2*drag/stiffness;
}


void Foam::magneticModels::magneticChargeModel::addTo
(
    const fiberParticle& p,
    const fiberCore::vector3& axis,
    const fiberCore::axisLinearisation& axisMotion,
    fiberCore::fiberMotionSystem& system
) const
{
    const poleAction& action = forces_[p.id()];
    system.addForce(toEigen(action.force));
    system.addTorque(toEigen(action.torque));
    if (fieldTorque_)
    {
        fiberCore::magneticCharges::addFieldTorque
        (
            system, axis, axisMotion, p.length(), p.diameter(), M_, H0_,
            toEigen(direction_)
        );
    }
}


fiberCore::vector3
Foam::magneticModels::magneticChargeModel::fieldTorque
(
    const fiberParticle& p,
    const fiberCore::vector3& axis
) const
{
    if (!fieldTorque_)
    {
        return fiberCore::vector3::Zero();
    }
    return fiberCore::magneticCharges::fieldTorque
    (
        axis, p.length(), p.diameter(), M_, H0_, toEigen(direction_)
    );
}


fiberCore::vector3 Foam::magneticModels::magneticChargeModel::moment
(
    const fiberParticle& p
) const
{
    // Charges +-q at the ends, q = M S (z.e_H)
    const auto poles = fiberCore::magneticCharges::poles
    (
        fiberCore::vector3::Zero(), toEigen(p.axis()), p.length(),
        p.diameter(), M_, toEigen(direction_)
    );
    return poles[0].charge*(poles[0].position - poles[1].position);
}


Foam::FixedList<Foam::vector, 2>
Foam::magneticModels::magneticChargeModel::wallForces
(
    const fiberParticle& p
) const
{
    return forces_[p.id()].wallForces;
}


fiberCore::tensor3
Foam::magneticModels::magneticChargeModel::pairStress
(
    const fiberParticle& p
) const
{
    return forces_[p.id()].stress;
}


// ************************************************************************* //
