/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "processorHalo.H"
#include "shearBox.H"
#include "fvMesh.H"
#include "PstreamBuffers.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Distance between two boxes, or from a point (a box of zero size) to one
Foam::scalar gap(const Foam::boundBox& a, const Foam::boundBox& b)
{
    Foam::scalar d2 = 0;
    for (Foam::direction c = 0; c < 3; ++c)
    {
        const Foam::scalar out = Foam::max
        (
            Foam::max(a.min()[c] - b.max()[c], b.min()[c] - a.max()[c]),
            0
        );
        d2 += out*out;
    }
    return Foam::sqrt(d2);
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::processorHalo::within
(
    const boundBox& bb,
    const point& p,
    const scalar reach
) const
{
    const vector& L = box_.L();
    for (const scalar sx : {-L.x(), 0.0, L.x()})
    {
        for (const scalar sy : {-L.y(), 0.0, L.y()})
        {
            const point q(p + vector(sx, sy, 0));
            if (gap(bb, boundBox(q, q)) < reach)
            {
                return true;
            }
        }
    }
    return false;
}


bool Foam::processorHalo::near
(
    const label proci,
    const point& c,
    const scalar reach,
    const bool images
) const
{
    const boundBox& bb = procBoxes_[proci];
    if (within(bb, c, reach))
    {
        return true;
    }
    if (!images)
    {
        return false;
    }
    // Mirrored in either wall, and translated by twice the gap
    const scalar H = box_.L().z();
    for
    (
        const scalar z
      : {
            2*box_.zMin() - c.z(), 2*box_.zMax() - c.z(),
            c.z() - 2*H, c.z() + 2*H
        }
    )
    {
        if (within(bb, point(c.x(), c.y(), z), reach))
        {
            return true;
        }
    }
    return false;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::processorHalo::processorHalo(const fvMesh& mesh, const shearBox& box)
:
    box_(box),
    procBoxes_(Pstream::nProcs()),
    bytes_(0),
    exchanges_(0),
    records_(0),
    recordExchanges_(0)
{
    const label me = Pstream::myProcNo();
    procBoxes_[me] = boundBox(mesh.points(), false);
    Pstream::gatherList(procBoxes_);
    Pstream::scatterList(procBoxes_);

    // A fiber crosses into a processor whose mesh lies within a cell
    const scalar cell =
        max(box.spacing(0), max(box.spacing(1), box.spacing(2)));
    DynamicList<label> neighbours;
    forAll(procBoxes_, proci)
    {
        const vector& L = box.L();
        bool touching = false;
        for (const scalar sx : {-L.x(), 0.0, L.x()})
        {
            for (const scalar sy : {-L.y(), 0.0, L.y()})
            {
                const vector s(sx, sy, 0);
                const boundBox& bb = procBoxes_[proci];
                touching = touching
                 || gap(procBoxes_[me], boundBox(bb.min() + s, bb.max() + s))
                  <= cell;
            }
        }
        if (proci != me && touching)
        {
            neighbours.append(proci);
        }
    }
    neighbours_.transfer(neighbours);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::List<Foam::fiberRecord> Foam::processorHalo::exchange
(
    const List<fiberRecord>& mine,
    const scalar reach,
    const bool images
) const
{
    if (!Pstream::parRun())
    {
        return List<fiberRecord>();
    }
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    forAll(procBoxes_, proci)
    {
        if (proci == Pstream::myProcNo())
        {
            continue;
        }
        DynamicList<fiberRecord> send;
        for (const fiberRecord& r : mine)
        {
            if (near(proci, r.centre, reach, images))
            {
                send.append(r);
            }
        }
        if (send.size())
        {
            UOPstream toProc(proci, buffers);
            toProc << send;
        }
    }
    const List<fiberRecord> halo(receive<fiberRecord>(buffers));
    records_ += halo.size();
    ++recordExchanges_;
    return halo;
}


void Foam::processorHalo::newStep()
{
    bytes_ = 0;
    exchanges_ = 0;
    records_ = 0;
    recordExchanges_ = 0;
}


void Foam::processorHalo::report(const label nMine) const
{
    if (!Pstream::parRun())
    {
        return;
    }
    const label nOthers = returnReduce(nMine, sumOp<label>()) - nMine;
    const scalar share =
        recordExchanges_ && nOthers
      ? scalar(records_)/(recordExchanges_*nOthers)
      : 0;
    Info<< "halo: " << returnReduce(bytes_, sumOp<scalar>())/Pstream::nProcs()
        << " bytes received per processor in " << exchanges_
        << " exchanges, at most " << returnReduce(bytes_, maxOp<scalar>())
        << "; the halos held "
        << returnReduce(share, sumOp<scalar>())/Pstream::nProcs()
        << " of the other processors' fibers" << endl;
}


// ************************************************************************* //
