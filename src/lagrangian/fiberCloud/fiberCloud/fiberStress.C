/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberStress.H"
#include "fiberCloud.H"
#include "wallPolyPatch.H"

#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::fiberStress::contribution>
Foam::fiberStress::contributionNames
({
    { contribution::stresslet, "stresslet" },
    { contribution::fieldCouple, "fieldCouple" },
    { contribution::contacts, "contacts" },
    { contribution::magnetic, "magnetic" },
    { contribution::inertia, "inertia" },
});


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::scalarField Foam::fiberStress::wallShear
(
    const volVectorField& U
) const
{
    // eta dU/dz on each wall: the face-normal gradient along the outward
    // normal, times that normal's z
    const fvMesh& mesh = cloud_.mesh();
    const scalar mid = 0.5*(cloud_.box().zMin() + cloud_.box().zMax());
    scalarField shear(4, Zero);
    scalarField area(2, Zero);
    forAll(mesh.boundary(), patchi)
    {
        if (!isA<wallPolyPatch>(mesh.boundaryMesh()[patchi]))
        {
            continue;
        }
        const vectorField gradU(U.boundaryField()[patchi].snGrad());
        const vectorField& Sf = mesh.Sf().boundaryField()[patchi];
        const vectorField& Cf = mesh.Cf().boundaryField()[patchi];
        forAll(Sf, facei)
        {
            const label wall = Cf[facei].z() > mid ? 1 : 0;
            const scalar nzA = Sf[facei].z();
            shear[2*wall] += nzA*gradU[facei].x();
            shear[2*wall + 1] += nzA*gradU[facei].y();
            area[wall] += mag(Sf[facei]);
        }
    }
    reduce(shear, sumOp<scalarField>());
    reduce(area, sumOp<scalarField>());
    forAll(shear, i)
    {
        shear[i] *= cloud_.fluidViscosity();
    }

    // The fibers pull the top wall by the force it gives them, the bottom
    // wall by the opposite
    for (const label wall : {0, 1})
    {
        const vector F(returnReduce(wallForces_[wall], sumOp<vector>()));
        const scalar sign = wall ? 1 : -1;
        shear[2*wall] += sign*F.x();
        shear[2*wall + 1] += sign*F.y();
    }
    forAll(shear, i)
    {
        shear[i] /= max(area[i/2], VSMALL);
    }
    return shear;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberStress::fiberStress(const fiberCloud& cloud)
:
    cloud_(cloud),
    parts_(contributionNames.size())
{
    clear();
    if (!Pstream::master())
    {
        return;
    }

    const Time& runTime = cloud.mesh().time();
    const fileName dir
    (
        runTime.globalPath()/"postProcessing"/cloud.name()/runTime.timeName()
    );
    mkDir(dir);
    file_.reset(new OFstream(dir/"stress.dat"));
    OFstream& os = file_();
    os.precision(std::numeric_limits<double>::max_digits10);
    const vector& L = cloud.box().L();
    os  << "# The suspension's stress [Pa], each step (fiberStress.H)" << nl
        << "# Sigma_ij: force component i on a plane of normal j; the walls"
        << " measure Sigma_xz" << nl
        << "# particle stress per box volume V = " << L.x()*L.y()*L.z()
        << " m^3: total = stresslet + fieldCouple + contacts + magnetic"
        << " + inertia" << nl
        << "# bulk Sigma_xz = eta gammaDot + total_xz; eta "
        << cloud.fluidViscosity() << " Pa s; fiber length "
        << cloud.fiberLength() << " m, diameter " << cloud.fiberDiameter()
        << " m" << nl
        << "# wall*: the wall's Sigma (eta dU/dz and the fibers' pull on"
        << " it by contact and on its images, per area); pp: <pp>; M: mean"
        << " magnetisation"
        << " [A/m]" << nl
        << "# t: the step's end (its stress is the solves', with the laws"
        << " at orientationScheme's axis); nFibers: the fibers summed" << nl
        << "# t gammaDot nFibers";
    const char* ij[9] = {"xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"};
    for (label k = -1; k < parts_.size(); ++k)
    {
        for (const char* c : ij)
        {
            os  << ' '
                << (k < 0 ? word("total") : contributionNames[contribution(k)])
                << '_' << c;
        }
    }
    os  << " wallBottom_xz wallBottom_yz wallTop_xz wallTop_yz"
        << " pp_xx pp_xy pp_xz pp_yy pp_yz pp_zz M_x M_y M_z" << nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberStress::clear()
{
    parts_ = tensor::zero;
    wallForces_ = Zero;
    pairForce_ = Zero;
    pairForceMagnitude_ = 0;
    orientation_ = Zero;
    moment_ = Zero;
    fibers_ = 0;
}


void Foam::fiberStress::write(const volVectorField& U)
{
    reduce(parts_, sumOp<tensorField>());
    reduce(orientation_, sumOp<symmTensor>());
    reduce(moment_, sumOp<vector>());
    reduce(fibers_, sumOp<scalar>());
    reduce(pairForce_, sumOp<vector>());
    reduce(pairForceMagnitude_, sumOp<scalar>());
    if (pairForceMagnitude_ > 0)
    {
        // What the walls miss beyond the fluid's transient
        Info<< "contact: net pair force " << pairForce_ << " N, "
            << mag(pairForce_)/pairForceMagnitude_ << " of the pair forces'"
            << " sum of magnitudes (lagged partners, friction scaled per"
            << " fiber)" << endl;
    }
    const scalarField walls(wallShear(U));
    if (!Pstream::master())
    {
        return;
    }

    const vector& L = cloud_.box().L();
    const scalar V = L.x()*L.y()*L.z();
    tensor total(Zero);
    for (const tensor& S : parts_)
    {
        total += S/V;
    }
    OFstream& os = file_();
    os  << cloud_.mesh().time().value() << ' ' << cloud_.shearRate() << ' '
        << fibers_;
    auto writeTensor = [&os](const tensor& S)
    {
        for (direction c = 0; c < tensor::nComponents; ++c)
        {
            os << ' ' << S[c];
        }
    };
    writeTensor(total);
    for (const tensor& S : parts_)
    {
        writeTensor(S/V);
    }
    for (const scalar s : walls)
    {
        os << ' ' << s;
    }
    const symmTensor pp(orientation_/max(fibers_, VSMALL));
    for (direction c = 0; c < symmTensor::nComponents; ++c)
    {
        os << ' ' << pp[c];
    }
    const vector M(moment_/V);
    os  << ' ' << M.x() << ' ' << M.y() << ' ' << M.z() << nl;
    os.flush();
}


// ************************************************************************* //
