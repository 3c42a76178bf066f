/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberRodWriter.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "SortableList.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// One fiber's data, gathered to the master
struct rod
{
    Foam::label id;
    Foam::vector centre, axis, U, omega;
    Foam::scalar length, diameter;
};

// Needed by List I/O; rods are the same fiber when their ids are
bool operator==(const rod& a, const rod& b)
{
    return a.id == b.id;
}

bool operator!=(const rod& a, const rod& b)
{
    return !(a == b);
}

Foam::Ostream& operator<<(Foam::Ostream& os, const rod& r)
{
    return os << r.id << ' ' << r.centre << ' ' << r.axis << ' ' << r.U
        << ' ' << r.omega << ' ' << r.length << ' ' << r.diameter;
}

Foam::Istream& operator>>(Foam::Istream& is, rod& r)
{
    return is >> r.id >> r.centre >> r.axis >> r.U >> r.omega >> r.length
        >> r.diameter;
}

// Two unit vectors normal to the unit axis a and to each other
void normals(const Foam::vector& a, Foam::vector& e1, Foam::vector& e2)
{
    e1 = a ^ (Foam::mag(a.x()) < 0.9 ? Foam::vector(1, 0, 0)
                                      : Foam::vector(0, 1, 0));
    e1 /= Foam::mag(e1);
    e2 = a ^ e1;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberRodWriter::writeSeries(const fileName& dir) const
{
    const word prefix(cloud_.name() + "_");
    SortableList<scalar> times;
    DynamicList<fileName> files;
    for (const fileName& f : readDir(dir, fileName::FILE))
    {
        if (f.hasExt("vtk") && f.startsWith(prefix))
        {
            const word t(f.lessExt().substr(prefix.size()));
            scalar value;
            if (readScalar(t, value))
            {
                times.append(value);
                files.append(f);
            }
        }
    }
    times.sort();

    OFstream os(dir/cloud_.name() + ".vtk.series");
    os  << "{" << nl << "  \"file-series-version\" : \"1.0\"," << nl
        << "  \"files\" : [" << nl;
    forAll(times, i)
    {
        os  << "    { \"name\" : \"" << files[times.indices()[i]].c_str()
            << "\", \"time\" : " << times[i] << " }"
            << (i + 1 < times.size() ? "," : "") << nl;
    }
    os  << "  ]" << nl << "}" << nl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberRodWriter::fiberRodWriter(const fiberCloud& cloud)
:
    cloud_(cloud)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberRodWriter::write() const
{
    List<List<rod>> procRods(Pstream::nProcs());
    List<rod>& mine = procRods[Pstream::myProcNo()];
    mine.setSize(cloud_.size());
    label i = 0;
    for (const fiberParticle& p : cloud_)
    {
        mine[i++] = rod
        {
            p.id(), p.position(), p.axis(), p.U(), p.omega(), p.length(),
            p.diameter()
        };
    }
    Pstream::gatherList(procRods);

    if (!Pstream::master())
    {
        return;
    }

    // All rods, in fiber order
    const List<rod> rods
    (
        ListListOps::combine<List<rod>>(procRods, accessOp<List<rod>>())
    );
    SortableList<label> ids(rods.size());
    forAll(rods, r)
    {
        ids[r] = rods[r].id;
    }
    ids.sort();

    const Time& runTime = cloud_.mesh().time();
    const fileName dir(runTime.globalPath()/"VTK"/cloud_.name());
    mkDir(dir);
    OFstream os(dir/cloud_.name() + "_" + runTime.timeName() + ".vtk");
    os.precision(10);

    const label nRods = rods.size();
    const label nPoly = nRods*(nSides + 2);
    os  << "# vtk DataFile Version 3.0" << nl
        << cloud_.name() << " fibers at t = " << runTime.timeName() << nl
        << "ASCII" << nl << "DATASET POLYDATA" << nl
        << "POINTS " << 2*nSides*nRods << " double" << nl;
    for (const label r : ids.indices())
    {
        const rod& f = rods[r];
        vector e1, e2;
        normals(f.axis, e1, e2);
        for (const scalar end : {-0.5, 0.5})
        {
            for (label k = 0; k < nSides; ++k)
            {
                const scalar phi = 2*M_PI*k/nSides;
                const point x
                (
                    f.centre + end*f.length*f.axis
                  + 0.5*f.diameter*(std::cos(phi)*e1 + std::sin(phi)*e2)
                );
                os  << x.x() << ' ' << x.y() << ' ' << x.z() << nl;
            }
        }
    }

    os  << "POLYGONS " << nPoly << ' ' << nRods*(nSides*5 + 2*(nSides + 1))
        << nl;
    for (label r = 0; r < nRods; ++r)
    {
        const label base = 2*nSides*r;
        for (label k = 0; k < nSides; ++k)
        {
            const label k1 = (k + 1) % nSides;
            os  << "4 " << base + k << ' ' << base + k1 << ' '
                << base + nSides + k1 << ' ' << base + nSides + k << nl;
        }
        for (const label cap : {0, 1})
        {
            os  << nSides;
            for (label k = 0; k < nSides; ++k)
            {
                os  << ' ' << base + cap*nSides
                     + (cap ? k : nSides - 1 - k);
            }
            os  << nl;
        }
    }

    os  << "CELL_DATA " << nPoly << nl
        << "SCALARS fiberId int 1" << nl << "LOOKUP_TABLE default" << nl;
    for (const label r : ids.indices())
    {
        for (label k = 0; k < nSides + 2; ++k)
        {
            os  << rods[r].id << nl;
        }
    }
    auto writeVectors = [&](const char* name, vector rod::*member)
    {
        os  << "VECTORS " << name << " double" << nl;
        for (const label r : ids.indices())
        {
            const vector& v = rods[r].*member;
            for (label k = 0; k < nSides + 2; ++k)
            {
                os  << v.x() << ' ' << v.y() << ' ' << v.z() << nl;
            }
        }
    };
    writeVectors("U", &rod::U);
    writeVectors("omega", &rod::omega);
    writeVectors("axis", &rod::axis);

    writeSeries(dir);
}


// ************************************************************************* //
