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
#include "Tuple2.H"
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
    asked_(Pstream::nProcs())
{
    warnUnknownKeys(dict, {"type"});

    // Ask each processor once for the cells of it this one maps, with the
    // offset to file its values under
    const latticeOwners& owners = cloud.box().owners();
    List<DynamicList<labelPair>> asking(Pstream::nProcs());
    forAll(owners.procs(), o)
    {
        const label proci = owners.procs()[o];
        if (proci >= 0 && proci != Pstream::myProcNo())
        {
            asking[proci].append(labelPair(o, owners.cells()[o]));
        }
    }
    if (Pstream::parRun())
    {
        labelList from;
        const List<labelPair> questions
        (
            cloud.halo().sendEach(asking, &from)
        );
        forAll(questions, i)
        {
            asked_[from[i]].append(questions[i]);
        }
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
    List<DynamicList<Tuple2<label, FixedList<scalar, 12>>>> answers
    (
        Pstream::nProcs()
    );
    forAll(asked_, proci)
    {
        for (const labelPair& cell : asked_[proci])
        {
            answers[proci].append
            (
                Tuple2<label, FixedList<scalar, 12>>
                (
                    cell.first(), local[cell.second()]
                )
            );
        }
    }
    for
    (
        const Tuple2<label, FixedList<scalar, 12>>& answer
      : cloud_.halo().sendEach(answers)
    )
    {
        mapped_[answer.first()] = answer.second();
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
