/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::processorHalo

Description
    What a processor needs of the others' fibers, and no more. The halo:
    the records of the fibers whose centres lie within a reach of this
    processor's mesh (periodic in x and y); the contact and magnetic pairs
    take their partners from it. The hand-over: what a model keeps of a
    fiber that has crossed to another processor, sent to the processors
    whose mesh lies within a cell of this one's. Lists for each processor
    (the deposits on its cells, the flow it samples, the reactions of the
    pairs evaluated here). Counts the bytes each processor receives and
    the seconds of the exchanges, for the log (OpenFOAM's own particle
    transfers are not counted).

SourceFiles
    processorHalo.C
    processorHaloTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef processorHalo_H
#define processorHalo_H

#include "boundBox.H"
#include "clockValue.H"
#include "fiberRecord.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fvMesh;
class shearBox;

/*---------------------------------------------------------------------------*\
                        Class processorHalo Declaration
\*---------------------------------------------------------------------------*/

class processorHalo
{
    // Private Data

        const shearBox& box_;

        //- Bounds of each processor's mesh
        List<boundBox> procBoxes_;

        //- Processors whose mesh lies within a cell of this one's
        labelList neighbours_;

        //- Bytes this processor received, and the exchanges, this step
        mutable scalar bytes_;
        mutable label exchanges_;

        //- Fiber records it received, and the exchanges of records
        mutable label records_;
        mutable label recordExchanges_;

        //- Seconds in the exchanges this step (packing, waiting, reading)
        mutable scalar seconds_;


    // Private Member Functions

        //- Distance from a box to a point's nearest copy by a period in
        //  x and y
        scalar distance(const boundBox& bb, const point& p) const;

        //- Distance between box a and box b's nearest copy by a period
        scalar distance(const boundBox& a, const boundBox& b) const;

        //- Receive what the processors sent, counting its bytes and
        //  time from start; with sources, the processor of each entry
        template<class T>
        List<T> receive
        (
            PstreamBuffers& buffers,
            const clockValue& start,
            labelList* sources = nullptr
        ) const;


public:

    // Constructors

        //- Gather the processors' mesh bounds
        processorHalo(const fvMesh& mesh, const shearBox& box);


    // Member Functions

        //- The other processors' records whose centres lie within reach
        //  of this processor's mesh; with sources, each one's processor
        List<fiberRecord> exchange
        (
            const List<fiberRecord>& mine,
            const scalar reach,
            labelList* sources = nullptr
        ) const;

        //- Send the offered entries to the neighbour processors; what they
        //  offered this one
        template<class T>
        List<T> handOver(const List<T>& offered) const;

        //- Send each processor its list; what they sent this one (with
        //  sources, each entry's processor)
        template<class T>
        List<T> sendEach
        (
            const UList<DynamicList<T>>& toEach,
            labelList* sources = nullptr
        ) const;

        //- Clear the counts for a new step
        void newStep();

        //- Log this step's bytes received per processor (mean, largest),
        //  the share of the other processors' fibers its halos took, for
        //  the number of this processor's fibers, and the seconds spent
        void report(const label nMine) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "processorHaloTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
