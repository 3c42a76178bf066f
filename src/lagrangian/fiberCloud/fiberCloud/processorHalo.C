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

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Distance from x to the interval [lo, hi] (zero inside)
Foam::scalar outside(const Foam::scalar x, const Foam::scalar lo,
    const Foam::scalar hi)
{
    return Foam::max(Foam::max(lo - x, x - hi), 0);
}


// The same for the nearest of x's copies by a period L
Foam::scalar outsidePeriodic(const Foam::scalar x, const Foam::scalar lo,
    const Foam::scalar hi, const Foam::scalar L)
{
    return Foam::min
    (
        outside(x, lo, hi),
        Foam::min(outside(x - L, lo, hi), outside(x + L, lo, hi))
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::scalar Foam::processorHalo::distance
(
    const boundBox& bb,
    const point& p
) const
{
    // Separable: the nearest copy in each direction
    const vector& L = box_.L();
    const scalar dx = outsidePeriodic(p.x(), bb.min().x(), bb.max().x(), L.x());
    const scalar dy = outsidePeriodic(p.y(), bb.min().y(), bb.max().y(), L.y());
    const scalar dz = outside(p.z(), bb.min().z(), bb.max().z());
    return Foam::sqrt(sqr(dx) + sqr(dy) + sqr(dz));
}


Foam::scalar Foam::processorHalo::distance
(
    const boundBox& a,
    const boundBox& b
) const
{
    // b's copies by a period in x and y; the nearest in each direction
    const vector& L = box_.L();
    scalar d2 = 0;
    for (direction c = 0; c < 3; ++c)
    {
        const scalar width = b.max()[c] - b.min()[c];
        const scalar lo = a.min()[c] - width, hi = a.max()[c];
        d2 += sqr
        (
            c < 2
          ? outsidePeriodic(b.min()[c], lo, hi, L[c])
          : outside(b.min()[c], lo, hi)
        );
    }
    return Foam::sqrt(d2);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::processorHalo::processorHalo(const fvMesh& mesh, const shearBox& box)
:
    box_(box),
    procBoxes_(Pstream::nProcs()),
    bytes_(0),
    exchanges_(0),
    records_(0),
    recordExchanges_(0),
    seconds_(0)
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
        if (proci != me && distance(procBoxes_[me], procBoxes_[proci]) <= cell)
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
    labelList* sources
) const
{
    List<DynamicList<fiberRecord>> toEach(procBoxes_.size());
    forAll(procBoxes_, proci)
    {
        for (const fiberRecord& r : mine)
        {
            if
            (
                proci != Pstream::myProcNo()
             && distance(procBoxes_[proci], r.centre) < reach
            )
            {
                toEach[proci].append(r);
            }
        }
    }
    const List<fiberRecord> halo(sendEach(toEach, sources));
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
    seconds_ = 0;
}


void Foam::processorHalo::report(const label nMine) const
{
    if (!Pstream::parRun())
    {
        return;
    }
    // The share over the processors that hold fibers
    const label nOthers = returnReduce(nMine, sumOp<label>()) - nMine;
    const scalar share =
        recordExchanges_ && nOthers
      ? scalar(records_)/(recordExchanges_*nOthers)
      : 0;
    const label holding = returnReduce(label(nMine > 0), sumOp<label>());
    Info<< "exchanges: "
        << returnReduce(bytes_, sumOp<scalar>())/Pstream::nProcs()
        << " bytes received per processor in " << exchanges_
        << " exchanges, at most " << returnReduce(bytes_, maxOp<scalar>())
        << "; the halos held "
        << returnReduce(share, sumOp<scalar>())/max(holding, 1)
        << " of the other processors' fibers; "
        << returnReduce(seconds_, sumOp<scalar>())/Pstream::nProcs()
        << " s in them (at most " << returnReduce(seconds_, maxOp<scalar>())
        << ")" << endl;
}


// ************************************************************************* //
