/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Function
    Foam::allProcessors

Description
    Every processor's list, on every processor, in processor order: the
    fiber records of a magnetic sum without a cut-off (or with
    checkCutoff's direct sum), where every fiber is a partner.

\*---------------------------------------------------------------------------*/

#ifndef allProcessors_H
#define allProcessors_H

#include "List.H"
#include "Pstream.H"
#include "ListListOps.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class T>
List<T> allProcessors(const List<T>& mine)
{
    List<List<T>> perProcessor(Pstream::nProcs());
    perProcessor[Pstream::myProcNo()] = mine;
    Pstream::gatherList(perProcessor);
    Pstream::scatterList(perProcessor);
    return ListListOps::combine<List<T>>(perProcessor, accessOp<List<T>>());
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
