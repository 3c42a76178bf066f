/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::latticeOwners

Description
    Where the lattice cells near a processor's own live: the processor and
    its local cell, for the block of lattice cells that covers this
    processor's cells and a halo of cells around them (periodic in x and y,
    clipped at the walls in z). No processor holds the whole lattice's
    map: each sends the others the cells of its own within their blocks.
    Asking for a cell beyond the block stops the run.

SourceFiles
    latticeOwners.C

\*---------------------------------------------------------------------------*/

#ifndef latticeOwners_H
#define latticeOwners_H

#include "labelList.H"
#include "FixedList.H"
#include "labelPair.H"
#include <array>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class latticeOwners Declaration
\*---------------------------------------------------------------------------*/

class latticeOwners
{
public:

    //- A block of lattice cells: first cell and cell count per direction
    typedef FixedList<label, 6> block;


private:

    // Private Data

        //- Lattice cells per direction
        FixedList<label, 3> n_;

        //- This processor's block
        block block_;

        //- Per direction: each lattice plane's place in the block (-1:
        //  outside)
        FixedList<labelList, 3> place_;

        //- Processor and local cell of each cell of the block (-1: none)
        labelList proc_;
        labelList cell_;


    // Private Member Functions

        //- The block covering the cells of the given lattice indices and
        //  halo cells around them
        block blockOf(const labelList& indices, const label halo) const;

        //- Offset in block b of lattice index i, -1 outside
        label offset(const block& b, const label i) const;

        //- Lattice cell (i, j, k) of lattice index i
        std::array<int, 3> ijkOf(const label i) const;

        //- Map block offset o to processor proci's local cell celli
        void set(const label o, const label proci, const label celli);


public:

    // Constructors

        //- For the lattice of n cells, whose cells of this processor have
        //  the lattice indices cellIndex, with halo cells around them
        latticeOwners
        (
            const FixedList<label, 3>& n,
            const labelList& cellIndex,
            const label halo
        );


    // Member Functions

        //- Processor owning lattice cell (i, j, k), and its local cell
        //  there
        labelPair owner(const std::array<int, 3>& ijk) const
        {
            const label o = mappedOffset(ijk);
            return labelPair(proc_[o], cell_[o]);
        }

        //- Offset in this processor's block of a mapped lattice cell
        label mappedOffset(const std::array<int, 3>& ijk) const;

        //- Cells of this processor's block
        label size() const { return proc_.size(); }

        //- Processor and local cell there of each cell of the block, by
        //  offset (-1: none)
        const labelList& procs() const { return proc_; }
        const labelList& cells() const { return cell_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
