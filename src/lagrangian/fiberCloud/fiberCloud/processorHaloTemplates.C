/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "processorHalo.H"
#include "PstreamBuffers.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class T>
Foam::List<T> Foam::processorHalo::receive
(
    PstreamBuffers& buffers,
    const clockValue& start,
    labelList* sources
) const
{
    labelList sizes;
    buffers.finishedSends(sizes);
    DynamicList<T> received;
    DynamicList<label> from;
    forAll(sizes, proci)
    {
        if (sizes[proci] > 0)
        {
            UIPstream fromProc(proci, buffers);
            const List<T> entries(fromProc);
            received.append(entries);
            from.append(labelList(entries.size(), proci));
            bytes_ += sizes[proci];
        }
    }
    if (sources)
    {
        sources->transfer(from);
    }
    ++exchanges_;
    seconds_ += double(start.elapsed());
    return received;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class T>
Foam::List<T> Foam::processorHalo::handOver(const List<T>& offered) const
{
    if (!Pstream::parRun())
    {
        return List<T>();
    }
    const clockValue start(clockValue::now());
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    if (offered.size())
    {
        for (const label proci : neighbours_)
        {
            UOPstream toProc(proci, buffers);
            toProc << offered;
        }
    }
    return receive<T>(buffers, start);
}


template<class T>
Foam::List<T> Foam::processorHalo::sendEach
(
    const UList<DynamicList<T>>& toEach,
    labelList* sources
) const
{
    if (!Pstream::parRun())
    {
        if (sources)
        {
            sources->clear();
        }
        return List<T>();
    }
    const clockValue start(clockValue::now());
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    forAll(toEach, proci)
    {
        if (proci != Pstream::myProcNo() && toEach[proci].size())
        {
            UOPstream toProc(proci, buffers);
            toProc << toEach[proci];
        }
    }
    return receive<T>(buffers, start, sources);
}


// ************************************************************************* //
