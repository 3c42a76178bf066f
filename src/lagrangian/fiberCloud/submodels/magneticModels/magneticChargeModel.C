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


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::magneticModels::magneticChargeModel::readMagnetisation
(
    const dictionary& dict
) const
{
    const dictionary& law = dict.subDict("magnetisation");
    const word type(law.get<word>("type"));
    if (type == "constant")
    {
        return law.get<scalar>("M");
    }
    if (type != "linear" && type != "saturating")
    {
        FatalIOErrorInFunction(law)
            << "magnetisation type " << type << " is not one of: constant"
            << " (M), linear (susceptibility), saturating (susceptibility,"
            << " saturation)" << exit(FatalIOError);
    }
    const scalar chi = law.get<scalar>("susceptibility");
    const scalar Ms = type == "saturating" ? law.get<scalar>("saturation") : 0;
    if (chi <= 0 || (type == "saturating" && Ms <= 0))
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


std::vector<fiberCore::magneticPole>
Foam::magneticModels::magneticChargeModel::sourcesOf
(
    const FixedList<scalar, 9>& j
) const
{
    const Eigen::Vector3d cj(j[1], j[2], j[3]);
    std::vector<fiberCore::magneticPole> sources;
    for
    (
        const fiberCore::magneticPole& pole
      : fiberCore::magneticCharges::poles
        (
            cj, Eigen::Vector3d(j[4], j[5], j[6]), j[7], j[8], M_,
            toEigen(direction_)
        )
    )
    {
        sources.push_back(pole);
        if (wallImages_)
        {
            fiberCore::magneticCharges::addWallImages
            (
                pole, cloud_.box().zMin(), cloud_.box().zMax(),
                reflections_, sources
            );
        }
    }
    for (fiberCore::magneticPole& source : sources)
    {
        source.position -= cj;
    }
    return sources;
}


Foam::FixedList<Foam::vector, 2>
Foam::magneticModels::magneticChargeModel::poleForces
(
    const fiberParticle& p,
    const bool useCutoff
) const
{
    const Eigen::Vector3d ci(toEigen(p.position()));
    const vector& L = cloud_.box().L();
    const auto poles = fiberCore::magneticCharges::poles
    (
        ci, toEigen(p.axis()), p.length(), p.diameter(), M_,
        toEigen(direction_)
    );

    Eigen::Vector3d F = Eigen::Vector3d::Zero(), T = Eigen::Vector3d::Zero();
    auto addFiber = [&](const label j, const Eigen::Vector3d& cj)
    {
        for (const fiberCore::magneticPole& a : poles)
        {
            Eigen::Vector3d Fa = Eigen::Vector3d::Zero();
            for (const fiberCore::magneticPole& b : sources_[j])
            {
                Fa += fiberCore::magneticCharges::coulomb
                (
                    a, fiberCore::magneticPole{cj + b.position, b.charge}
                );
            }
            F += Fa;
            T += (a.position - ci).cross(Fa);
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
                addFiber(j, ci + d);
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
                        addFiber(j, ci + dn);
                    }
                }
            }
        }
    }

    // The fiber's own wall images (its real poles excluded)
    if (wallImages_)
    {
        std::vector<fiberCore::magneticPole> own;
        for (const fiberCore::magneticPole& pole : poles)
        {
            fiberCore::magneticCharges::addWallImages
            (
                pole, cloud_.box().zMin(), cloud_.box().zMax(), reflections_,
                own
            );
        }
        fiberCore::magneticCharges::addForceAndTorque(poles, ci, own, F, T);
    }

    return FixedList<vector, 2>({toFoam(F), toFoam(T)});
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::magneticModels::magneticChargeModel::magneticChargeModel
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    magneticModel(dict, cloud),
    H0_(dict.get<scalar>("H0")),
    direction_(dict.get<vector>("direction")),
    M_(0),
    fieldTorque_(dict.get<bool>("fieldTorque")),
    shells_(dict.get<label>("periodicShells")),
    wallImages_(dict.get<bool>("wallImages")),
    reflections_(dict.getOrDefault<label>("reflections", 1)),
    cutoff_(dict.getOrDefault<scalar>("cutoff", 0)),
    checkCutoff_(dict.getOrDefault<bool>("checkCutoff", false))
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
        sources_.push_back(sourcesOf(j));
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
    scalar error = 0, scale = 0;
    for (const fiberParticle& p : cloud_)
    {
        forces_.insert(p.id(), poleForces(p, true));
        if (checkCutoff_ && cutoff_ > 0)
        {
            const vector direct(poleForces(p, false)[0]);
            error = max(error, mag(forces_[p.id()][0] - direct));
            scale = max(scale, mag(direct));
        }
    }
    if (checkCutoff_ && cutoff_ > 0)
    {
        Info<< "magnetic: cut-off " << cutoff_ << " m, force error "
            << returnReduce(error, maxOp<scalar>())
              /max(returnReduce(scale, maxOp<scalar>()), VSMALL)
            << " of the largest direct force" << endl;
    }
}


Foam::scalar Foam::magneticModels::magneticChargeModel::maxDeltaT() const
{
    if (!fieldTorque_ || M_*H0_ == 0)
    {
        return GREAT;
    }
    const fiberCore::fiberShape shape
    (
        cloud_.fiberLength(), cloud_.fiberDiameter(), cloud_.fiberDensity()
    );
    // The field torque's stiffness mu0 M S l H0 over the rotational drag
    // across the axis
    const scalar stiffness = fiberCore::magneticCharges::fieldTorqueScale
    (
        shape.length(), shape.diameter(), M_, H0_
    );
    const fiberCore::vector3 z(0, 0, 1), across(1, 0, 0);
    const scalar drag = across.dot
    (
        fiberCore::spheroidDrag(shape, cloud_.fluidViscosity())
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
    const FixedList<vector, 2>& FT = forces_[p.id()];
    system.addForce(toEigen(FT[0]));
    system.addTorque(toEigen(FT[1]));
    if (fieldTorque_)
    {
        fiberCore::magneticCharges::addFieldTorque
        (
            system, axis, axisMotion, p.length(), p.diameter(), M_, H0_,
            toEigen(direction_)
        );
    }
}


// ************************************************************************* //
