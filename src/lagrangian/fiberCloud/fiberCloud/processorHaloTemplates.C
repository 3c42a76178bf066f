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
Foam::List<T> Foam::processorHalo::receive(PstreamBuffers& buffers) const
{
    labelList sizes;
    buffers.finishedSends(sizes);
    DynamicList<T> received;
    forAll(sizes, proci)
    {
        if (sizes[proci] > 0)
        {
            UIPstream fromProc(proci, buffers);
            received.append(List<T>(fromProc));
            bytes_ += sizes[proci];
        }
    }
    ++exchanges_;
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
    const List<T> received(receive<T>(buffers));
    seconds_ += double(start.elapsed());
    return received;
}


// ************************************************************************* //
