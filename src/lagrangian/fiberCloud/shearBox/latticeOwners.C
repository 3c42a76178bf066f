/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "latticeOwners.H"
#include <vector>
#include "Pstream.H"
#include "PstreamBuffers.H"
#include "Tuple2.H"
#include "error.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::latticeOwners::block Foam::latticeOwners::blockOf
(
    const labelList& indices,
    const label halo
) const
{
    block b;
    for (direction d = 0; d < 3; ++d)
    {
        // The lattice planes in direction d that hold cells
        const label stride = d == 0 ? 1 : d == 1 ? n_[0] : n_[0]*n_[1];
        std::vector<bool> held(std::size_t(n_[d]), false);
        for (const label i : indices)
        {
            held[(i/stride) % n_[d]] = true;
        }
        label first = 0, count = n_[d];
        if (d == 2)
        {
            // Clipped at the walls
            label lo = n_[d], hi = -1;
            for (label k = 0; k < n_[d]; ++k)
            {
                if (held[k])
                {
                    lo = min(lo, k);
                    hi = max(hi, k);
                }
            }
            first = max(lo - halo, 0);
            count = min(hi + halo, n_[d] - 1) - first + 1;
        }
        else
        {
            // Periodic: all but the longest run of empty planes
            label gap = 0, gapEnd = 0;
            for (label k = 0, run = 0; k < 2*n_[d]; ++k)
            {
                run = held[k % n_[d]] ? 0 : run + 1;
                if (run > gap && run <= n_[d])
                {
                    gap = run;
                    gapEnd = k;
                }
            }
            first = (gapEnd + 1) % n_[d];
            count = n_[d] - gap + 2*halo;
            first = (first - halo + n_[d]*(halo/n_[d] + 1)) % n_[d];
            if (count >= n_[d])
            {
                first = 0;
                count = n_[d];
            }
        }
        b[d] = first;
        b[3 + d] = max(count, 0);
    }
    return b;
}


Foam::label Foam::latticeOwners::offset(const block& b, const label i) const
{
    const std::array<int, 3> ijk(ijkOf(i));
    label o = 0;
    for (label d = 2; d >= 0; --d)
    {
        const label k =
            d == 2 ? ijk[d] - b[d] : (ijk[d] - b[d] + n_[d]) % n_[d];
        if (k < 0 || k >= b[3 + d])
        {
            return -1;
        }
        o = o*b[3 + d] + k;
    }
    return o;
}


std::array<int, 3> Foam::latticeOwners::ijkOf(const label i) const
{
    return {{int(i % n_[0]), int((i/n_[0]) % n_[1]), int(i/(n_[0]*n_[1]))}};
}


Foam::label Foam::latticeOwners::mappedOffset
(
    const std::array<int, 3>& ijk
) const
{
    const label o0 = place_[0][ijk[0]];
    const label o1 = place_[1][ijk[1]];
    const label o2 = place_[2][ijk[2]];
    const label o =
        min(o0, min(o1, o2)) < 0 ? -1 : o0 + block_[3]*(o1 + block_[4]*o2);
    if (o < 0 || proc_[o] < 0)
    {
        FatalErrorInFunction
            << "lattice cell (" << ijk[0] << ' ' << ijk[1] << ' ' << ijk[2]
            << ") of " << n_ << " is beyond the cells this processor maps,"
            << " its own and a halo around them (block " << block_ << ")"
            << exit(FatalError);
    }
    return o;
}


void Foam::latticeOwners::set
(
    const label o,
    const label proci,
    const label celli
)
{
    if (proc_[o] != -1)
    {
        FatalErrorInFunction
            << "two cells share a lattice position (block " << block_
            << ", offset " << o << ")" << exit(FatalError);
    }
    proc_[o] = proci;
    cell_[o] = celli;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::latticeOwners::latticeOwners
(
    const FixedList<label, 3>& n,
    const labelList& cellIndex,
    const label halo
)
:
    n_(n),
    block_(blockOf(cellIndex, halo)),
    proc_(block_[3]*block_[4]*block_[5], -1),
    cell_(proc_.size(), -1)
{
    for (direction d = 0; d < 3; ++d)
    {
        place_[d].setSize(n_[d], -1);
        for (label k = 0; k < block_[3 + d]; ++k)
        {
            place_[d][(block_[d] + k) % n_[d]] = k;
        }
    }

    const label me = Pstream::myProcNo();
    List<block> blocks(Pstream::nProcs());
    blocks[me] = block_;
    Pstream::gatherList(blocks);
    Pstream::scatterList(blocks);

    // Each processor sends the others its cells within their blocks
    if (!Pstream::parRun())
    {
        forAll(cellIndex, celli)
        {
            set(offset(block_, cellIndex[celli]), me, celli);
        }
        return;
    }
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    forAll(blocks, proci)
    {
        DynamicList<labelPair> inBlock;
        forAll(cellIndex, celli)
        {
            const label o = offset(blocks[proci], cellIndex[celli]);
            if (o >= 0 && proci == me)
            {
                set(o, me, celli);
            }
            else if (o >= 0)
            {
                inBlock.append(labelPair(cellIndex[celli], celli));
            }
        }
        if (proci != me && inBlock.size())
        {
            UOPstream toProc(proci, buffers);
            toProc << inBlock;
        }
    }
    labelList sizes;
    buffers.finishedSends(sizes);
    forAll(sizes, proci)
    {
        if (proci != me && sizes[proci] > 0)
        {
            UIPstream fromProc(proci, buffers);
            for (const labelPair& c : List<labelPair>(fromProc))
            {
                set(offset(block_, c.first()), proci, c.second());
            }
        }
    }
}


// ************************************************************************* //
