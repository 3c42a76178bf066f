/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "latticeSampling.H"
#include "fiberCloud.H"
#include "eigenConversion.H"
#include "fvcGrad.H"
#include "dictionaryKeys.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace samplingModels
{
    defineTypeNameAndDebug(latticeSampling, 0);
    addToRunTimeSelectionTable(samplingModel, latticeSampling, dictionary);
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

const Foam::FixedList<Foam::scalar, 12>&
Foam::samplingModels::latticeSampling::values
(
    const std::array<int, 3>& ijk
) const
{
    return mapped_[cloud_.box().owners().mappedOffset(ijk)];
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::samplingModels::latticeSampling::latticeSampling
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    samplingModel(dict, cloud),
    kernel_(cloud.box().kernel()),
    mapped_(cloud.box().owners().size()),
    timeIndex_(-1),
    asked_(Pstream::nProcs()),
    asking_(Pstream::nProcs())
{
    warnUnknownKeys(dict, {"type"});

    // Ask each processor once for its cells this one maps
    const latticeOwners& owners = cloud.box().owners();
    List<DynamicList<label>> cells(Pstream::nProcs());
    forAll(owners.procs(), o)
    {
        const label proci = owners.procs()[o];
        if (proci >= 0 && proci != Pstream::myProcNo())
        {
            asking_[proci].append(o);
            cells[proci].append(owners.cells()[o]);
        }
    }
    labelList from;
    const labelList questions(cloud.halo().sendEach(cells, &from));
    forAll(questions, i)
    {
        asked_[from[i]].append(questions[i]);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::samplingModels::latticeSampling::update(const volVectorField& U)
{
    if (U.time().timeIndex() == timeIndex_)
    {
        return;
    }
    timeIndex_ = U.time().timeIndex();
    const volTensorField gradU(fvc::grad(U));
    List<FixedList<scalar, 12>> local(U.size());
    forAll(local, celli)
    {
        for (direction c = 0; c < 3; ++c)
        {
            local[celli][c] = U[celli][c];
        }
        for (direction c = 0; c < 9; ++c)
        {
            local[celli][3 + c] = gradU[celli][c];
        }
    }

    const latticeOwners& owners = cloud_.box().owners();
    forAll(mapped_, o)
    {
        if (owners.procs()[o] == Pstream::myProcNo())
        {
            mapped_[o] = local[owners.cells()[o]];
        }
    }
    if (!Pstream::parRun())
    {
        return;
    }
    // The answers come by processor, each in the order it was asked
    List<DynamicList<FixedList<scalar, 12>>> answers(Pstream::nProcs());
    forAll(asked_, proci)
    {
        for (const label celli : asked_[proci])
        {
            answers[proci].append(local[celli]);
        }
    }
    labelList from;
    const List<FixedList<scalar, 12>> values
    (
        cloud_.halo().sendEach(answers, &from)
    );
    labelList next(Pstream::nProcs(), 0);
    forAll(values, i)
    {
        mapped_[asking_[from[i]][next[from[i]]++]] = values[i];
    }
}


fiberCore::localFlow Foam::samplingModels::latticeSampling::sample
(
    const fiberParticle& p
) const
{
    FixedList<scalar, 12> sum(Zero);
    for
    (
        const fiberCore::kernelWeight& w
      : kernel_.weights(toEigen(p.position()))
    )
    {
        const FixedList<scalar, 12>& v = values(w.ijk);
        forAll(sum, c)
        {
            sum[c] += w.weight*v[c];
        }
    }
    return flow
    (
        vector(sum[0], sum[1], sum[2]),
        tensor
        (
            sum[3], sum[4], sum[5],
            sum[6], sum[7], sum[8],
            sum[9], sum[10], sum[11]
        )
    );
}


// ************************************************************************* //
