/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberCloud.H"
#include "fiberPacking.H"
#include "fiberRodWriter.H"
#include "surfaceFields.H"
#include "eigenConversion.H"
#include "wallPolyPatch.H"
#include "fvmSup.H"
#include "spheroidStresslet.H"
#include "sceneEstimates.H"
#include "subStepGrid.H"
#include "mortonOrder.H"
#include "dictionaryKeys.H"
#include "submodelLaws.H"
#include "logPrecision.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<fiberCore::orientationScheme>
Foam::fiberCloud::orientationSchemeNames
({
    { fiberCore::orientationScheme::Euler, "Euler" },
    { fiberCore::orientationScheme::midpoint, "midpoint" },
});


const Foam::Enum<Foam::fiberCloud::subStepSelection>
Foam::fiberCloud::subStepSelectionNames
({
    { subStepSelection::all, "all" },
    { subStepSelection::needing, "needing" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Ranges the validation cases cover; outside them the start-up warns
const Foam::scalar maxValidatedReynolds = 0.1;
const Foam::scalar maxValidatedStokes = 1e-3;
// Two-way, a pulled fiber samples its own disturbance and moves too fast,
// by a fraction of l/dx that depends on the fluid solver and on where the
// fiber lies in its cell (along its axis at a cell vertex to across it at
// a cell centre; validation/pulledFiber): 0.17 to 0.77 on fiberFoam, 0.12
// to 0.28 on vorticityPotentialFoam; with the stresslet to the fluid, a
// Jeffery period within 1 % up to l/dx 0.8 (validation/jefferyOrbit)
const Foam::scalar maxLengthOverCellForDrag = 0.5;
Foam::Pair<Foam::scalar> selfInducedErrorPerLengthOverCell
(
    const Foam::word& solver
)
{
    return solver == "vorticityPotentialFoam"
      ? Foam::Pair<Foam::scalar>(0.12, 0.28)
      : Foam::Pair<Foam::scalar>(0.17, 0.77);
}
const Foam::scalar maxValidatedLengthOverCellStresslet = 0.8;
const Foam::scalar maxValidatedVolumeFraction = 0.01;
const Foam::scalar maxValidatedNumberDensity = 1;

// Explicit two-way coupling with particle inertia: the fiber's rotational
// inertia against the fluid's in the kernel (8 cells) went unstable at 0.9
// (pulledFiber, 32^3) and ran at 0.03 (16^3)
const Foam::scalar maxStableInertiaRatio = 0.1;

// A sub-step's cost per fiber (each moved, the pair searches rebuilt) over
// a sub-stepping fiber's solve (its pairs, contacts and motion), fitted to
// the DPMFoam comparison's held scene and --scale at 10^5: the sub-steps
// are made finer than the stiffest fiber asks where that costs less
const Foam::scalar subStepMoveCost = 0.2;

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberCloud::readFluidProperties()
{
    const IOdictionary& transport =
        mesh_.lookupObject<IOdictionary>("transportProperties");

    const word model(transport.get<word>("transportModel"));
    if (model != "Newtonian")
    {
        FatalIOErrorInFunction(transport)
            << "transportModel " << model << ": the fibers' drag, contacts"
            << " and coupling use one Newtonian viscosity nu; set"
            << " transportModel Newtonian" << exit(FatalIOError);
    }
    nu_ = dimensionedScalar("nu", dimViscosity, transport).value();
    if (!transport.found("rho"))
    {
        FatalIOErrorInFunction(transport)
            << "keyword 'rho' (the fluid density, kg/m3) is missing: the"
            << " fiber cloud needs it for the drag and the coupling"
            << exit(FatalIOError);
    }
    rho_ = transport.get<scalar>("rho");
    if (rho_ <= 0 || nu_ <= 0)
    {
        FatalIOErrorInFunction(transport)
            << "rho = " << rho_ << " and nu = " << nu_
            << " must be positive" << exit(FatalIOError);
    }
}


void Foam::fiberCloud::addFibers(const List<fiberPlacement>& placements)
{
    checkFitsBox(placements.size());
    fiberPacking packing(box_, length_, diameter_);
    const vector top(box_.origin() + box_.L());

    forAll(placements, i)
    {
        const vector& c = placements[i].first();
        const vector& a = placements[i].second();
        if (mag(a) < VSMALL)
        {
            FatalErrorInFunction
                << "fiber " << i << ": its axis is zero" << exit(FatalError);
        }
        const fiberPlacement p(c, a/mag(a));
        if (cmptMin(c - box_.origin()) < 0 || cmptMin(top - c) < 0)
        {
            FatalErrorInFunction
                << "fiber " << i << ": centre " << c << " is outside the box "
                << box_.origin() << " to " << top << exit(FatalError);
        }
        const scalar clearance =
            box_.wallClearance(c, p.second(), length_, diameter_);
        if (clearance < 0)
        {
            FatalErrorInFunction
                << "fiber " << i << " (centre " << c << ", axis " << a
                << ") cuts a wall by " << -clearance << " m: both ends must"
                << " stay at least D/2 from the walls z = " << box_.zMin()
                << " and " << box_.zMax() << exit(FatalError);
        }
        const label j = packing.overlapping(p);
        if (j >= 0)
        {
            FatalErrorInFunction
                << "fibers " << j << " and " << i << " overlap (centres "
                << placements[j].first() << " and " << c << "): the surface"
                << " gap of every pair must be positive" << exit(FatalError);
        }
        packing.add(p);
    }

    // Each fiber goes to the lowest processor whose mesh holds its centre
    labelList owner(placements.size(), Pstream::nProcs());
    labelList cell(placements.size(), -1);
    forAll(placements, i)
    {
        cell[i] = mesh_.findCell(placements[i].first());
        if (cell[i] >= 0)
        {
            owner[i] = Pstream::myProcNo();
        }
    }
    Pstream::listCombineGather(owner, minEqOp<label>());
    Pstream::listCombineScatter(owner);

    forAll(placements, i)
    {
        if (owner[i] == Pstream::nProcs())
        {
            FatalErrorInFunction
                << "fiber " << i << ": no cell holds its centre "
                << placements[i].first() << exit(FatalError);
        }
        if (owner[i] == Pstream::myProcNo())
        {
            addParticle
            (
                new fiberParticle
                (
                    mesh_,
                    placements[i].first(),
                    cell[i],
                    placements[i].second(),
                    length_,
                    diameter_,
                    i
                )
            );
        }
    }
}


void Foam::fiberCloud::checkFitsBox(const label n) const
{
    const scalar reach = length_ + diameter_;
    const scalar side = min(box_.L().x(), box_.L().y());
    auto refuse = [&](const char* what, const scalar limit)
    {
        FatalIOErrorInFunction(dict_.subDict("fibers"))
            << "fibers: length + diameter = " << reach << " m " << what
            << " (" << limit << " m); shorten the fibers or enlarge the box"
            << " (Lx, Ly, Lz)" << exit(FatalIOError);
    };
    if (reach > side)
    {
        refuse("exceeds the box's side min(Lx, Ly): a fiber along it would"
            " overlap its own periodic image", side);
    }
    if (reach > box_.L().z())
    {
        refuse("exceeds the gap Lz: a fiber could not turn between the"
            " walls", box_.L().z());
    }
    if (reach >= 0.5*side && (contact_->type() != "none" || n > 1))
    {
        refuse("reaches half the box's side min(Lx, Ly)/2: placement and"
            " contacts see each pair through its nearest periodic image"
            " only, and a farther image could touch", 0.5*side);
    }
}


Foam::FixedList<Foam::vector, 2> Foam::fiberCloud::meanWallVelocities() const
{
    FixedList<vector, 2> U(Zero);
    FixedList<scalar, 2> area(Zero);
    forAll(mesh_.boundary(), patchi)
    {
        if (!isA<wallPolyPatch>(mesh_.boundaryMesh()[patchi]))
        {
            continue;
        }
        const scalarField& A = mesh_.magSf().boundaryField()[patchi];
        const vectorField& Uw = U_.boundaryField()[patchi];
        const scalarField zf(mesh_.Cf().boundaryField()[patchi].component(2));
        forAll(A, facei)
        {
            const label top = zf[facei] > 0.5*(box_.zMin() + box_.zMax());
            U[top] += A[facei]*Uw[facei];
            area[top] += A[facei];
        }
    }
    forAll(U, wall)
    {
        reduce(U[wall], sumOp<vector>());
        reduce(area[wall], sumOp<scalar>());
        U[wall] /= max(area[wall], VSMALL);
    }
    return U;
}


void Foam::fiberCloud::readWrittenFibers()
{
    const word& timeName = mesh_.time().timeName();
    if (!state_.found("nFibers"))
    {
        FatalErrorInFunction
            << "time " << timeName << " was written by a run, but "
            << state_.objectPath().c_str() << " does not record how many"
            << " fibers it wrote (nFibers): the time was not written"
            << " completely (the run stopped while writing?). Restart from"
            << " an earlier written time, or, if "
            << (timeName/cloud::prefix/name()).c_str() << " is complete,"
            << " add 'nFibers <its number>;' to that file" << exit(FatalError);
    }
    const label written = state_.get<label>("nFibers");

    const label nRead = nFibers();
    if (nRead != written)
    {
        // What each processor found
        const fileName dir
        (
            (
                Pstream::parRun()
              ? fileName("processor" + Foam::name(Pstream::myProcNo()))
              : fileName()
            )/timeName/cloud::prefix/name()
        );
        const fileName path(mesh_.time().globalPath()/dir);
        stringList found(Pstream::nProcs());
        found[Pstream::myProcNo()] =
            dir + ": " + Foam::name(size()) + " fibers read"
          + (isFile(path/"coordinates") ? "" : ", no coordinates");
        Pstream::gatherList(found);
        Pstream::scatterList(found);

        FatalErrorInFunction
            << "time " << timeName << ": " << state_.objectPath().c_str()
            << " records " << written << " fibers written, but " << nRead
            << " were read:";
        for (const string& line : found)
        {
            FatalError<< nl << "    " << line.c_str();
        }
        FatalError
            << nl << "Restore the missing files (decomposePar -time "
            << timeName << " or reconstructPar -time " << timeName
            << " write them again from a complete copy), or restart from an"
            << " earlier written time" << exit(FatalError);
    }

    fiberParticle::readFields(*this);
    Info<< "Read " << nRead << " fibers" << endl;

    // The contacts and the charges take the fibers' size from the
    // dictionary: it must be the size they were written with
    label changed = 0;
    for (const fiberParticle& p : *this)
    {
        changed +=
            mag(p.length() - length_) > 1e-9*length_
         || mag(p.diameter() - diameter_) > 1e-9*diameter_;
    }
    reduce(changed, sumOp<label>());
    if (changed)
    {
        FatalIOErrorInFunction(dict_.subDict("fibers"))
            << changed << " of the " << nRead
            << " fibers written at time " << timeName << " have another"
            << " length or diameter than fibers/length " << length_
            << " and fibers/diameter " << diameter_ << ": the size cannot"
            << " change at a restart; set the written size, or start a new"
            << " case" << exit(FatalIOError);
    }
}


void Foam::fiberCloud::printScene() const
{
    auto printStepLimit = [](const char* limit, const scalar dt)
    {
        Info<< "    " << limit;
        if (dt < GREAT)
        {
            Info<< dt << " s" << nl;
        }
        else
        {
            Info<< "none" << nl;
        }
    };
    const scalar gammaDot = shearRate_;

    const fiberCore::fiberShape shape(length_, diameter_, density_);
    const fiberCore::spheroidResistance& r = shape.resistance();
    const scalar eta = fluidViscosity();
    const scalar a = shape.a();
    const scalar tauTranslation = shape.mass()/(6*M_PI*eta*a*r.YA());
    const scalar tauRotation =
        shape.inertiaPerpendicular()/(8*M_PI*eta*a*a*a*r.YC());
    const scalar Re = rho_*gammaDot*length_*length_/eta;
    const scalar St = particleInertia_
        ? gammaDot*max(tauTranslation, tauRotation) : 0;
    const scalar cell =
        min(min(box_.spacing(0), box_.spacing(1)), box_.spacing(2));
    const scalar V = box_.L().x()*box_.L().y()*box_.L().z();
    const label N = nFibers();
    const scalar phi = N*shape.volume()/V;
    const scalar nl3 = N*pow3(length_)/V;
    const scalar inertiaRatio = shape.inertiaPerpendicular()
       /(rho_*8*pow3(cell)*sqr(0.5*cell));

    Info<< nl << "Fiber scene:" << nl
        << "    fibers N                  " << N << nl
        << "    l, D, l/D                 " << length_ << " m, " << diameter_
        << " m, " << shape.aspectRatio() << nl
        << "    equivalent spheroid re    " << shape.spheroidAspectRatio()
        << nl
        << "    shear rate                " << gammaDot << " 1/s" << nl
        << "    Jeffery period            "
        << (gammaDot > 0
          ? 2*M_PI/gammaDot*(shape.spheroidAspectRatio()
          + 1/shape.spheroidAspectRatio()) : GREAT) << " s" << nl
        << "    Reynolds rho gammaDot l^2/eta " << Re << nl
        << "    Stokes gammaDot tau_p     " << St << nl
        << "    l/dx (smallest cell)      " << length_/cell << nl
        << "    volume fraction           " << phi << nl
        << "    n l^3                     " << nl3 << nl
        << "    I_perp/(rho 8 dx^3 (dx/2)^2) " << inertiaRatio << nl;
    if (subStepFraction_ != 1)
    {
        Info<< "    sub-steps at " << subStepFraction_ << " of these limits"
            << (subStepFraction_ > 1 ? ", beyond them" : "") << nl;
    }
    printStepLimit
    (
        "contact: largest stable dt of a lone contact ",
        contact_->maxDeltaT()
    );
    printStepLimit
    (
        "field torque: largest monotone dt 2/K ", magnetic_->maxDeltaT()
    );
    printStepLimit
    (
        "magnetic poles: largest stable dt where two meet ",
        magnetic_->meetingPolesStepLimit()
    );
    Info<< endl;

    auto warnAbove = [](const char* group, scalar value, scalar limit)
    {
        if (value > limit)
        {
            WarningInFunction
                << group << " = " << value << " exceeds " << limit
                << ", the largest the validation cases cover" << endl;
        }
    };
    warnAbove("Reynolds number", Re, maxValidatedReynolds);
    warnAbove("Stokes number", St, maxValidatedStokes);
    if (coupling_->type() != "oneWay")
    {
        // The fluid solver running the cloud, whose range applies
        const word solver(getEnv("FOAM_EXECUTABLE"));
        const Pair<scalar> range(selfInducedErrorPerLengthOverCell(solver));
        const scalar lOverDx = length_/cell;
        Info<< "    two-way: a fiber samples its own disturbance; pulled,"
            << " it moves " << 100*range.first()*lOverDx << " to "
            << 100*range.second()*lOverDx << " % too fast at l/dx = "
            << lOverDx << " on " << solver << " (validation/pulledFiber)"
            << endl;
        if (lOverDx > maxLengthOverCellForDrag)
        {
            WarningInFunction
                << "l/dx = " << lOverDx << " exceeds "
                << maxLengthOverCellForDrag << ": two-way coupled, a pulled"
                << " fiber samples its own disturbance and moves "
                << range.first() << " to " << range.second() << " times"
                << " l/dx too fast (validation/pulledFiber); fewer cells"
                << " (lower nx, ny, nz) lower it" << endl;
        }
        if (coupling_->takesStresslet())
        {
            warnAbove("l/dx (two-way coupled with the stresslet)",
                length_/cell, maxValidatedLengthOverCellStresslet);
        }
        if (particleInertia_)
        {
            warnAbove("fiber/kernel rotational inertia (two-way coupled)",
                inertiaRatio, maxStableInertiaRatio);
        }
    }
    warnAbove("volume fraction", phi, maxValidatedVolumeFraction);
    warnAbove("n l^3", nl3, maxValidatedNumberDensity);
    printTermShares(shape, N/V);
}


void Foam::fiberCloud::printTermShares
(
    const fiberCore::fiberShape& shape,
    const scalar n
) const
{
    const bool contacts = contact_->type() != "none";
    const scalar nl3 = n*pow3(length_);
    if (!contacts && nl3 > 1)
    {
        WarningInFunction
            << "n l^3 = " << nl3 << ": the fibers meet within"
            << " each orbit, and with contact none they pass through each"
            << " other; set contact type roughContact" << endl;
    }
    if (!(shearRate_ > 0))
    {
        Info<< "Terms: no shear, so no shares against the shear's force"
            << nl << endl;
        return;
    }
    const fiberCore::sceneEstimates shares
    (
        shape, fluidViscosity(), shearRate_, n,
        bodyForce_->force(shape).norm(), magnetic_->largestFieldTorque(),
        magnetic_->magnetisation()
    );

    // A term that is on with a share below 'negligible' could be switched
    // off; one that is off with a share above it is missing
    const scalar negligible = 1e-2;
    Info<< "Terms against the shear's force or torque on a typical fiber"
        << " (negligible below " << negligible << "):" << nl;
    auto report = [&](const char* term, const scalar share, const bool on)
    {
        Info<< "    " << term << ' ' << share << (on ? "" : " (off)");
        return on && share < negligible;
    };
    if (report("particle inertia, Stokes number", shares.inertia,
        particleInertia_))
    {
        Info<< ": negligible, particleInertia false would change the"
            << " motion by about as much"
            << (contacts ? " (but inertia-free contacts take the viscous"
                " step limit, which can need more sub-steps)" : "");
    }
    Info<< nl;
    const bool bodyForce = bodyForce_->type() != "none";
    if (report("body force/drag", shares.bodyForce, bodyForce))
    {
        Info<< ": negligible, bodyForce none";
    }
    Info<< nl;
    const bool magnetic = magnetic_->type() != "none";
    if
    (
        report("field torque/shear torque", shares.fieldTorque,
            shares.fieldTorque > 0)
    )
    {
        Info<< ": negligible, fieldTorque false";
    }
    Info<< nl;
    Info<< "    magnetic pairs/drag, at the mean spacing "
        << shares.magneticPairs << ", poles a diameter apart (chained) "
        << shares.touchingPoles << (magnetic ? "" : " (off)");
    if (magnetic && shares.touchingPoles < negligible)
    {
        Info<< ": negligible, the pole sums (most of the cloud's time) could"
            << " go: magnetic none"
            << (shares.fieldTorque < negligible ? "" : ", which also drops"
                " the field torque that matters");
    }
    Info<< nl;
    if
    (
        report("contacts, n l^3 (fibers an orbit sweeps)", shares.contacts,
            contacts)
     && shares.bodyForce < negligible
     && (!magnetic || shares.touchingPoles < negligible)
    )
    {
        Info<< ": few encounters, no weight on the walls and no poles"
            << " pulling fibers together or onto the walls' images, contact"
            << " none (the walls then stop the fibers geometrically) saves"
            << " the contact search and its sub-steps";
    }
    Info<< nl << endl;
    if (!contacts && shares.bodyForce > negligible)
    {
        WarningInFunction
            << "body force/drag " << shares.bodyForce << " with contact"
            << " none: the fibers come to rest on a wall, which stops them"
            << " geometrically (no friction, no lubrication, and the wall's"
            << " stress does not see their load); set contact type"
            << " roughContact" << endl;
    }
    if (!particleInertia_ && shares.inertia > negligible)
    {
        WarningInFunction
            << "particleInertia false, but the Stokes number "
            << shares.inertia << " exceeds " << negligible
            << ": set particleInertia true" << endl;
    }
}


void Foam::fiberCloud::addStress
(
    const fiberParticle& p,
    const fiberCore::fiberShape& shape,
    const tensor& stresslet,
    const fiberCore::vector3& z0,
    const fiberCore::vector3& zLaw,
    const fiberCore::vector3& v,
    const fiberCore::vector3& omega,
    const scalar lever,
    const scalar weight
)
{
    typedef fiberStress::contribution part;
    stress_->add(part::stresslet, stresslet, weight);
    // The field torque at the axis its linearisation reaches with omega
    stress_->add
    (
        part::fieldCouple,
        toFoam
        (
            fiberCore::coupleStress
            (
                magnetic_->fieldTorque
                (
                    p, fiberCore::rotateAxis(z0, omega, lever)
                )
            )
        ),
        weight
    );
    const contactAction contacts(contact_->action(v, omega));
    stress_->add(part::contacts, toFoam(contacts.stress), weight);
    stress_->addWallForces(contacts.wallForces, weight);
    stress_->addPairForce(contacts.pairForce, weight);
    stress_->addWallForces(magnetic_->wallForces(p), weight);
    stress_->add(part::magnetic, toFoam(magnetic_->pairStress(p)), weight);
    if (particleInertia_)
    {
        // Off the walls' shear flow
        const scalar height = (p.position().z() - box_.zMin())/box_.L().z();
        const fiberCore::vector3 vOff
        (
            v - toEigen
            (
                (1 - height)*wallVelocities_[0] + height*wallVelocities_[1]
            )
        );
        const fiberCore::tensor3 reynolds(vOff*vOff.transpose());
        stress_->add(part::inertia, -shape.mass()*toFoam(reynolds), weight);
    }
    stress_->addFiber(toFoam(zLaw), toFoam(magnetic_->moment(p)), weight);
}


void Foam::fiberCloud::sampleFlowProfile()
{
    const label nz = box_.n()[2], perLayer = box_.n()[0]*box_.n()[1];
    List<vector> sums(nz, Zero);
    forAll(U_, celli)
    {
        sums[box_.cellIndex(celli)/perLayer] += U_[celli];
    }
    Pstream::listCombineGather(sums, plusEqOp<vector>());
    Pstream::listCombineScatter(sums);
    std::vector<Eigen::Vector3d> layers;
    for (const vector& sum : sums)
    {
        layers.push_back(toEigen(sum/perLayer));
    }
    flowProfile_.reset
    (
        new fiberCore::gapProfile
        (
            box_.zMin(), box_.L().z(), toEigen(wallVelocities_[0]), layers,
            toEigen(wallVelocities_[1])
        )
    );
}


void Foam::fiberCloud::recordFibers()
{
    records_.clear();
    for (fiberParticle& p : *this)
    {
        p.place() = records_.size();
        records_.append(fiberRecord(p));
    }
}


void Foam::fiberCloud::orderByPosition()
{
    const fiberCore::vector3 origin(toEigen(box_.origin()));
    const fiberCore::vector3 L(toEigen(box_.L()));
    std::vector<std::pair<std::uint64_t, fiberParticle*>> fibers;
    fibers.reserve(size());
    for (fiberParticle& p : *this)
    {
        fibers.emplace_back
        (
            fiberCore::mortonKey(toEigen(p.position()), origin, L), &p
        );
    }
    for (const auto& f : fibers)
    {
        remove(f.second);
    }
    std::stable_sort
    (
        fibers.begin(), fibers.end(),
        [](const std::pair<std::uint64_t, fiberParticle*>& a,
           const std::pair<std::uint64_t, fiberParticle*>& b)
        {
            return a.first < b.first;
        }
    );
    // Each fiber copied afresh in that order, all before the old are freed,
    // so that the allocator lays the copies out one after another: a list
    // in order whose particles lie scattered still misses the cache at each
    for (const auto& f : fibers)
    {
        addParticle(new fiberParticle(*f.second));
    }
    for (const auto& f : fibers)
    {
        delete f.second;
    }
}


Foam::scalar Foam::fiberCloud::fiberStepLimit(const fiberParticle& p) const
{
    return
        subStepFraction_*min(contact_->stepLimit(p), magnetic_->stepLimit(p));
}


Foam::scalar Foam::fiberCloud::ownStep
(
    const fiberParticle& p,
    const scalar dtSub,
    const label left
) const
{
    const scalar multiple =
        std::floor(fiberStepLimit(p)/dtSub*(1 + 1e-9));
    return dtSub*min(max(multiple, scalar(1)), scalar(left));
}


Foam::label Foam::fiberCloud::selectSubStepping
(
    const scalar dt,
    labelList& asking
)
{
    label n = 0;
    asking = 0;
    for (fiberParticle& p : *this)
    {
        const scalar limit = fiberStepLimit(p);
        p.subStepping() = limit < dt*(1 - 1e-9);
        p.nextSolve() = p.subStepping() ? 0 : dt;
        if (p.subStepping())
        {
            ++n;
            const scalar own = std::ceil(dt/limit - SMALL);
            ++asking[label(min(own, scalar(asking.size() - 1)))];
        }
    }
    Pstream::listCombineGather(asking, plusEqOp<label>());
    Pstream::listCombineScatter(asking);
    return n;
}


void Foam::fiberCloud::evolveFiber
(
    fiberParticle& p,
    const scalar dt,
    const scalar dtMove,
    const scalar weight,
    scalar& slip,
    scalar& perpendicularSlip
)
{
    const fiberCore::localFlow flow = sampling_->sample(p);
    const fiberCore::fiberShape shape(p.length(), p.diameter(), density_);
    const submodelLaws laws
    (
        p, shape, flow, hydrodynamics_(), contact_(), magnetic_(),
        bodyForce_->force(shape)
    );
    const vector centre(p.position());
    const fiberCore::fiberState old
    {
        toEigen(centre), toEigen(p.axis()), toEigen(p.U()), toEigen(p.omega())
    };

    // Without wall contacts the walls stop the fibers' ends by themselves
    const fiberCore::stoppingWalls walls{box_.zMin(), box_.zMax()};
    const fiberCore::fiberStepResult step = step_.take
    (
        shape, old, laws, dt, contact_->walls() ? nullptr : &walls
    );
    frictionRatio_ = max(frictionRatio_, step.frictionRatio);
    const fiberCore::vector3& v = step.v;
    const fiberCore::vector3& omega = step.omega;
    const fiberCore::vector3& zLaw = step.zLaw;
    const fiberCore::vector3& z0 = old.axis;

    // Hydrodynamic reaction on the fluid, and the totals on the fibers
    fiberCore::vector3 Fh, Th;
    hydrodynamics_->forceAndTorque(shape, zLaw, flow, v, omega, Fh, Th);
    const fiberCore::tensor3 drag
    (
        hydrodynamics_->translationalDrag(shape, zLaw)
    );
    const scalar heldDrag = max
    (
        fiberCore::largestSymmetricEigenvalue(step.heldDrag(drag)), 0
    );
    // The stresslet, where the stress output or the coupling takes it
    const tensor S
    (
        stress_.valid() || coupling_->takesStresslet()
      ? toFoam(hydrodynamics_->stresslet(shape, zLaw, flow, omega))
      : tensor::zero
    );
    coupling_->deposit(centre, toFoam(zLaw), p.diameter(),
        weight*toFoam(Fh), weight*toFoam(Th), weight*S, weight*heldDrag);
    forceOnFibers_ += weight*toFoam(Fh);
    torqueOnFibers_ += weight*((centre ^ toFoam(Fh)) + toFoam(Th));

    if (stress_.valid())
    {
        addStress(p, shape, S, z0, zLaw, v, omega, step.lever, weight);
    }

    const fiberCore::vector3 w(flow.u - v);
    slip += weight*w.norm();
    perpendicularSlip += weight*(w - w.dot(zLaw)*zLaw).norm();

    p.U() = toFoam(v);
    p.omega() = toFoam(omega);
    p.axis() =
        dtMove == dt
      ? toFoam(step.axis)
      : toFoam(fiberCore::rotateAxis(old.axis, omega, dtMove));
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberCloud::fiberCloud(const word& cloudName, const volVectorField& U)
:
    Cloud<fiberParticle>(U.mesh(), cloudName, false),
    mesh_(U.mesh()),
    U_(U),
    dict_
    (
        IOobject
        (
            cloudName + "Properties",
            mesh_.time().constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    rho_(0),
    nu_(0),
    length_(dict_.subDict("fibers").get<scalar>("length")),
    diameter_(dict_.subDict("fibers").get<scalar>("diameter")),
    density_(dict_.subDict("fibers").get<scalar>("density")),
    particleInertia_(dict_.get<bool>("particleInertia")),
    step_
    (
        orientationSchemeNames.get("orientationScheme", dict_),
        particleInertia_
    ),
    // The deposits' points lie within D/2 of their fiber's centre
    box_(mesh_, diameter_),
    halo_(mesh_, box_),
    maxSubCycles_(dict_.getOrDefault<label>("maxSubCycles", 100)),
    subStepFraction_(dict_.getOrDefault<scalar>("subStepFraction", 1)),
    subStepFibers_
    (
        subStepSelectionNames.getOrDefault
        (
            "subStepFibers", dict_, subStepSelection::needing
        )
    ),
    wallVelocities_(Zero),
    shearRate_(0),
    state_
    (
        IOobject
        (
            cloudName + "State",
            mesh_.time().timeName(),
            "uniform",
            mesh_,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        )
    ),
    meanSlip_(state_.getOrDefault<scalar>("meanSlip", 0)),
    meanPerpendicularSlip_
    (
        state_.getOrDefault<scalar>("meanPerpendicularSlip", 0)
    ),
    frictionRatio_(0),
    forceOnFibers_(Zero),
    torqueOnFibers_(Zero)
{
    readFluidProperties();
    if (maxSubCycles_ < 1)
    {
        FatalIOErrorInFunction(dict_)
            << "maxSubCycles " << maxSubCycles_ << " must be at least 1 (the"
            << " most cloud sub-steps per fluid step)" << exit(FatalIOError);
    }
    if (!(subStepFraction_ > 0 && subStepFraction_ <= 2))
    {
        FatalIOErrorInFunction(dict_)
            << "subStepFraction " << subStepFraction_ << " must be in (0, 2]"
            << " (the sub-step as a fraction of the stiffest stable step;"
            << " 1 takes the stated limits)" << exit(FatalIOError);
    }
    wallVelocities_ = meanWallVelocities();
    shearRate_ =
        mag(wallVelocities_[1].x() - wallVelocities_[0].x())/box_.L().z();

    try
    {
        fiberCore::fiberShape(length_, diameter_, density_);
    }
    catch (const std::domain_error& e)
    {
        FatalIOErrorInFunction(dict_.subDict("fibers"))
            << e.what() << exit(FatalIOError);
    }

    // A submodel given by its type alone ('contact none;') is the
    // dictionary { type none; }
    for
    (
        const word& name
      : wordList
        ({
            "initialFibers", "sampling", "hydrodynamics", "bodyForce",
            "coupling", "magnetic", "contact"
        })
    )
    {
        if (dict_.found(name) && !dict_.isDict(name))
        {
            dictionary submodel;
            submodel.add("type", dict_.get<word>(name));
            dict_.set(name, submodel);
        }
    }

    warnUnknownKeys
    (
        dict_,
        {
            "fibers", "initialFibers", "hydrodynamics",
            "sampling", "bodyForce", "coupling", "magnetic", "contact",
            "particleInertia", "orientationScheme", "maxSubCycles",
            "subStepFraction", "subStepFibers", "history", "writeStress"
        }
    );

    Info<< "Fiber cloud " << cloudName << " submodels:" << endl;
    sampling_ = samplingModel::New(dict_.subDict("sampling"), *this);
    hydrodynamics_ = hydrodynamicModel::New(dict_.subDict("hydrodynamics"),
        *this);
    bodyForce_ = bodyForceModel::New(dict_.subDict("bodyForce"), *this);
    coupling_ = couplingModel::New(dict_.subDict("coupling"), *this);
    magnetic_ = magneticModel::New(dict_.subDict("magnetic"), *this);
    contact_ = contactModel::New(dict_.subDict("contact"), *this);

    if (!particleInertia_ && !hydrodynamics_->active())
    {
        FatalIOErrorInFunction(dict_)
            << "particleInertia false needs hydrodynamics: with neither,"
            << " a fiber's motion is undetermined" << exit(FatalIOError);
    }

    // A time a run wrote (its state records the fiber count) is read whole;
    // at the start of the case, fibers given there are read, otherwise the
    // initial fibers are placed
    if (state_.found("nFibers") || mesh_.time().startTimeIndex() > 0)
    {
        readWrittenFibers();
        checkFitsBox(nFibers());
    }
    else if (nFibers())
    {
        fiberParticle::readFields(*this);
        Info<< "Read " << nFibers() << " fibers given at the start" << endl;
        checkFitsBox(nFibers());
    }
    else
    {
        addFibers
        (
            fiberInjectionModel::New(dict_.subDict("initialFibers"), *this)
                ->placements()
        );
        Info<< "Placed " << nFibers() << " fibers" << endl;
    }
    state_.set("nFibers", nFibers());

    if (dict_.found("history"))
    {
        history_.reset(new fiberHistory(dict_.subDict("history"), *this));
    }
    if (dict_.getOrDefault<bool>("writeStress", true))
    {
        stress_.reset(new fiberStress(*this));
    }

    printScene();
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::fiberCloud> Foam::fiberCloud::New
(
    const word& cloudName,
    const volVectorField& U
)
{
    IOobject properties
    (
        cloudName + "Properties",
        U.time().constant(),
        U.mesh()
    );
    if (!properties.typeHeaderOk<IOdictionary>(true))
    {
        Info<< "No " << properties.name() << ": the carrier fluid alone"
            << endl;
        return nullptr;
    }
    Info<< "Constructing the fiber cloud" << endl;
    return autoPtr<fiberCloud>(new fiberCloud(cloudName, U));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::fiberCloud::nFibers() const
{
    return returnReduce(size(), sumOp<label>());
}


void Foam::fiberCloud::evolve()
{
    const scalar dt = mesh_.time().deltaTValue();
    const clockValue start(clockValue::now());

    orderByPosition();
    sampleFlowProfile();
    coupling_->clear();
    if (stress_.valid())
    {
        stress_->clear();
    }
    frictionRatio_ = 0;
    forceOnFibers_ = Zero;
    torqueOnFibers_ = Zero;

    // Sub-steps where the contact stiffness or the field torque needs a
    // shorter step; the limit is read again at each sub-step, and the rest
    // of the step is split again where it has fallen below the sub-step
    times_.newStep();
    halo_.newStep();
    label subSteps = 0, left = 1;
    scalar dtSub = dt, smallest = dt, done = 0;
    const char* limitedBy = "";
    scalar sumSpeed = 0, maxSpin = 0, slip = 0, perpendicularSlip = 0;
    // Whether only the fibers that need them take the sub-steps after the
    // first, each solving at its own limit's multiple of the sub-step (the
    // particles' nextSolve(); subStepping() at the sub-steps they solve);
    // how many here, and their solves
    bool selective = false;
    label nSubStepping = 0, solves = 0;
    while (left > 0)
    {
        if (selective)
        {
            for (fiberParticle& p : *this)
            {
                p.subStepping() = p.nextSolve() < done + 0.5*dtSub;
            }
        }
        recordFibers();
        times_.time
        (
            cloudTimes::magnetic,
            [&]{ magnetic_->update(subSteps == 0, selective); }
        );
        times_.time
        (
            cloudTimes::contacts, [&]{ contact_->update(selective); }
        );
        // Each limit, what sets it, and the settings that would relax it
        struct stepLimit
        {
            scalar dt;
            const char* name;
            const char* advice;
        };
        const std::array<stepLimit, 3> limits
        {{
            {
                contact_->maxDeltaT(), "contacts",
                "the contacts' stiffness F_c/(2 roughness) needs it; lower"
                " deltaT, raise the roughness or maxSubCycles"
            },
            {
                magnetic_->maxDeltaT(), "field torque",
                "the field torque's relaxation 2/K needs it; lower deltaT,"
                " H0 or M, or raise maxSubCycles"
            },
            {
                magnetic_->poleStepLimit(), "magnetic poles",
                "the pull of poles closing on each other needs it; lower"
                " deltaT or raise maxSubCycles, or switch contacts on"
                " (roughContact keeps poles a diameter apart)"
            }
        }};
        const stepLimit& tightest = *std::min_element
        (
            limits.begin(), limits.end(),
            [](const stepLimit& a, const stepLimit& b)
            {
                return a.dt < b.dt;
            }
        );
        const scalar limit = subStepFraction_*tightest.dt;
        if (!subSteps || limit < dtSub*(1 - 1e-9))
        {
            // The steps the stiffest fiber needs; with the fibers at their
            // own multiples of the sub-step, the sub-step is split into
            // whole parts instead, which keep their solves (at most twice
            // as many sub-steps, each fiber solving as its own limit asks).
            // Counted in scalars: a vanishing limit asks for more than a
            // label holds
            const scalar needed =
                max(std::ceil((dt - done)/limit - SMALL), scalar(1));
            if (subSteps + needed > maxSubCycles_)
            {
                FatalErrorInFunction
                    << "the cloud needs a step below " << limit << " s, i.e. "
                    << subSteps + needed << " sub-steps of the fluid step "
                    << dt
                    << " s, more than maxSubCycles " << maxSubCycles_ << ": "
                    << tightest.advice;
                if (subStepFraction_ < 1)
                {
                    FatalError
                        << "; or raise subStepFraction " << subStepFraction_
                        << " towards 1";
                }
                FatalError << exit(FatalError);
            }
            left =
                selective
              ? left*label(std::ceil(dtSub/limit - SMALL))
              : label(needed);
            dtSub = (dt - done)/left;
            smallest = min(smallest, dtSub);
            limitedBy = tightest.name;
        }
        if
        (
            !subSteps && left > 1
         && subStepFibers_ == subStepSelection::needing
        )
        {
            labelList asking(left + 1);
            nSubStepping = selectSubStepping(dt, asking);
            selective = true;
            left = fiberCore::sharedSubSteps
            (
                std::vector<int>(asking.begin(), asking.end()), left,
                maxSubCycles_, nFibers(), subStepMoveCost
            );
            dtSub = dt/left;
            smallest = min(smallest, dtSub);
        }
        times_.time(cloudTimes::fiberSolves, [&]
        {
            sampling_->update(U_);
            for (fiberParticle& p : *this)
            {
                // A free fiber solves once for the fluid step, a sub-stepping
                // one for its own multiple of the sub-step, and each moves
                // on at those velocities until it solves again
                if (selective && !p.subStepping() && subSteps)
                {
                    p.axis() = toFoam
                    (
                        fiberCore::rotateAxis
                        (
                            toEigen(p.axis()), toEigen(p.omega()), dtSub
                        )
                    );
                    continue;
                }
                scalar dtSolve = dtSub;
                if (selective)
                {
                    dtSolve = dt;
                    if (p.subStepping())
                    {
                        dtSolve = ownStep(p, dtSub, left);
                        p.nextSolve() = done + dtSolve;
                        ++solves;
                    }
                }
                // The kernels' errors (invalid shape, singular system) name
                // the quantity; the fiber and the time are added here
                try
                {
                    evolveFiber
                    (
                        p, dtSolve, dtSub, dtSolve/dt, slip, perpendicularSlip
                    );
                }
                catch (const std::exception& e)
                {
                    FatalErrorInFunction
                        << "fiber " << p.id() << " at time "
                        << mesh_.time().timeName() << ": " << e.what()
                        << exit(FatalError);
                }
                if
                (
                    !std::isfinite(magSqr(p.U()))
                 || !std::isfinite(magSqr(p.omega()))
                )
                {
                    FatalErrorInFunction
                        << "fiber " << p.id() << " at time "
                        << mesh_.time().timeName() << ": velocity " << p.U()
                        << ", angular velocity " << p.omega() << " are not"
                        << " finite (sub-step " << dtSub << " s); lower deltaT"
                        << exit(FatalError);
                }
            }
        });
        times_.time(cloudTimes::tracking, [&]
        {
            fiberParticle::trackingData td(*this);
            Cloud<fiberParticle>::move(*this, td, dtSub);
        });
        done += dtSub;
        ++subSteps;
        --left;
    }
    for (const fiberParticle& p : *this)
    {
        sumSpeed += mag(p.U());
        maxSpin = max(maxSpin, mag(p.omega()));
    }

    coupling_->finish();
    reduce(forceOnFibers_, sumOp<vector>());
    reduce(torqueOnFibers_, sumOp<vector>());

    // Means over the fibers of their time means over the step
    const label nSamples = nFibers();
    meanSlip_ = returnReduce(slip, sumOp<scalar>())/max(nSamples, 1);
    meanPerpendicularSlip_ =
        returnReduce(perpendicularSlip, sumOp<scalar>())/max(nSamples, 1);
    state_.set("meanSlip", meanSlip_);
    state_.set("meanPerpendicularSlip", meanPerpendicularSlip_);
    if (subSteps > 1)
    {
        Info<< "fiberCloud: " << subSteps << " sub-steps, down to " << smallest
            << " s, for the " << limitedBy;
        if (selective)
        {
            const label n = returnReduce(nSubStepping, sumOp<label>());
            Info<< ", taken by " << n << " of " << nFibers() << " fibers"
                << " (solving "
                << scalar(returnReduce(solves, sumOp<label>()))/max(n, 1)
                << " times each on average)";
            if (Pstream::parRun())
            {
                Info<< " (at most "
                    << returnReduce(nSubStepping, maxOp<label>())
                    << " on a processor)";
            }
        }
        Info<< endl;
    }
    contact_->report();
    magnetic_->report();
    halo_.report(size());
    if (contact_->walls())
    {
        Info<< "contact: largest friction/(mu |F_n|) "
            << returnReduce(frictionRatio_, maxOp<scalar>()) << endl;
    }

    if (history_.valid())
    {
        history_->record();
    }
    if (stress_.valid())
    {
        stress_->write(U_);
    }

    const label N = nFibers();
    state_.set("nFibers", N);
    reduce(sumSpeed, sumOp<scalar>());
    reduce(maxSpin, maxOp<scalar>());
    const scalar took = double(start.elapsed());
    times_.finishStep(took);
    times_.report(Info);
    Info<< "fiberCloud: " << N << " fibers, mean |U| "
        << sumSpeed/max(N, 1) << ", max |omega| " << maxSpin << ", took "
        << took << " s" << endl;

    // The momentum balance is checked to round-off
    const fullPrecisionLog balance;
    Info<< "fiberCloud: force, torque on fibers " << forceOnFibers_ << " "
        << torqueOnFibers_ << "; to fluid " << coupling_->forceToFluid()
        << " " << coupling_->torqueToFluid() << "; held drag rate K dt up to "
        << gMax(coupling_->dragRate().field())*dt << endl;
}


Foam::tmp<Foam::fvVectorMatrix> Foam::fiberCloud::SU
(
    const volVectorField& U
) const
{
    const volScalarField::Internal& K = coupling_->dragRate();
    return
        fvm::Su(momentumSource() + K*U.oldTime().internalField(), U)
      - fvm::Sp(K, U);
}


void Foam::fiberCloud::reportHeldDrag(const volVectorField& U) const
{
    const scalarField& K = coupling_->dragRate().field();
    const vector F = rho_*gSum
    (
        mesh_.V()*K*(U.oldTime().primitiveField() - U.primitiveField())
    );
    Info<< "fiberCloud: implicit held-drag force on the fluid " << F
        << " N (beyond the fibers' reaction; zero in steady flow)" << endl;
}


void Foam::fiberCloud::writeFields() const
{
    fiberParticle::writeFields(*this);
    fiberRodWriter(*this).write();
}


// ************************************************************************* //
