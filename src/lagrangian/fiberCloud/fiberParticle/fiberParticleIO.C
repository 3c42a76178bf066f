/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberParticle.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const std::size_t Foam::fiberParticle::sizeofFields
(
    sizeof(fiberParticle) - offsetof(fiberParticle, axis_)
);


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberParticle::fiberParticle
(
    const polyMesh& mesh,
    Istream& is,
    bool readFields,
    bool newFormat
)
:
    particle(mesh, is, readFields, newFormat),
    subStepping_(false),
    nextSolve_(0),
    place_(-1)
{
    if (readFields)
    {
        if (is.format() == IOstream::ASCII)
        {
            is  >> axis_ >> U_ >> omega_ >> length_ >> diameter_ >> id_
                >> subStepping_ >> nextSolve_;
        }
        else if (!is.checkLabelSize<>() || !is.checkScalarSize<>())
        {
            // Non-native label or scalar size
            is.beginRawRead();
            readRawScalar(is, axis_.data(), vector::nComponents);
            readRawScalar(is, U_.data(), vector::nComponents);
            readRawScalar(is, omega_.data(), vector::nComponents);
            readRawScalar(is, &length_);
            readRawScalar(is, &diameter_);
            readRawLabel(is, &id_);
            is.endRawRead();
        }
        else
        {
            is.read(reinterpret_cast<char*>(&axis_), sizeofFields);
        }
    }

    is.check(FUNCTION_NAME);
}


void Foam::fiberParticle::readFields(Cloud<fiberParticle>& c)
{
    const bool valid = c.size();

    // Fibers read from the positions need every field of theirs
    if (valid)
    {
        string missing;
        for
        (
            const word& field
          : wordList
            ({"origId", "axis", "U", "omega", "length", "diameter", "fiberId"})
        )
        {
            if (!isFile(c.fieldIOobject(field, IOobject::NO_READ).objectPath()))
            {
                missing += " " + field;
            }
        }
        if (missing.size())
        {
            FatalErrorInFunction
                << "the cloud " << c.name() << " at time "
                << c.time().timeName() << " holds " << c.size()
                << " fibers (read from "
                << (c.time().timePath()/cloud::prefix/c.name()).c_str()
                << ") but not their fields" << missing.c_str() << ": restore"
                << " them (decomposePar and reconstructPar carry them with"
                << " the positions) or restart from an earlier written time"
                << exit(FatalError);
        }
    }

    particle::readFields(c);

    IOField<vector> axis(c.fieldIOobject("axis", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, axis);
    IOField<vector> U(c.fieldIOobject("U", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, U);
    IOField<vector> omega(c.fieldIOobject("omega", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, omega);
    IOField<scalar> l(c.fieldIOobject("length", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, l);
    IOField<scalar> D(c.fieldIOobject("diameter", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, D);
    IOField<label> id(c.fieldIOobject("fiberId", IOobject::MUST_READ), valid);
    c.checkFieldIOobject(c, id);

    label i = 0;
    for (fiberParticle& p : c)
    {
        p.axis_ = axis[i];
        p.U_ = U[i];
        p.omega_ = omega[i];
        p.length_ = l[i];
        p.diameter_ = D[i];
        p.id_ = id[i];
        ++i;
    }
}


void Foam::fiberParticle::writeFields(const Cloud<fiberParticle>& c)
{
    particle::writeFields(c);

    const label np = c.size();

    IOField<vector> axis(c.fieldIOobject("axis", IOobject::NO_READ), np);
    IOField<vector> U(c.fieldIOobject("U", IOobject::NO_READ), np);
    IOField<vector> omega(c.fieldIOobject("omega", IOobject::NO_READ), np);
    IOField<scalar> l(c.fieldIOobject("length", IOobject::NO_READ), np);
    IOField<scalar> D(c.fieldIOobject("diameter", IOobject::NO_READ), np);
    IOField<label> id(c.fieldIOobject("fiberId", IOobject::NO_READ), np);

    label i = 0;
    for (const fiberParticle& p : c)
    {
        axis[i] = p.axis_;
        U[i] = p.U_;
        omega[i] = p.omega_;
        l[i] = p.length_;
        D[i] = p.diameter_;
        id[i] = p.id_;
        ++i;
    }

    axis.write(np > 0);
    U.write(np > 0);
    omega.write(np > 0);
    l.write(np > 0);
    D.write(np > 0);
    id.write(np > 0);
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

Foam::Ostream& Foam::operator<<(Ostream& os, const fiberParticle& p)
{
    if (os.format() == IOstream::ASCII)
    {
        os  << static_cast<const particle&>(p)
            << token::SPACE << p.axis_
            << token::SPACE << p.U_
            << token::SPACE << p.omega_
            << token::SPACE << p.length_
            << token::SPACE << p.diameter_
            << token::SPACE << p.id_
            << token::SPACE << p.subStepping_
            << token::SPACE << p.nextSolve_;
    }
    else
    {
        os  << static_cast<const particle&>(p);
        os.write
        (
            reinterpret_cast<const char*>(&p.axis_),
            fiberParticle::sizeofFields
        );
    }

    os.check(FUNCTION_NAME);
    return os;
}


// ************************************************************************* //
