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
    const shearBox& box = cloud_.box();
    const labelPair owner(box.owner(ijk));
    if (owner.first() == Pstream::myProcNo())
    {
        return local_[owner.second()];
    }
    return remote_[box.index(ijk)];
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
    timeIndex_(-1)
{
    warnUnknownKeys(dict, {"type"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::samplingModels::latticeSampling::update(const volVectorField& U)
{
    if (U.time().timeIndex() != timeIndex_)
    {
        timeIndex_ = U.time().timeIndex();
        remote_.clear();
        const volTensorField gradU(fvc::grad(U));
        local_.setSize(U.size());
        forAll(local_, celli)
        {
            for (direction c = 0; c < 3; ++c)
            {
                local_[celli][c] = U[celli][c];
            }
            for (direction c = 0; c < 9; ++c)
            {
                local_[celli][3 + c] = gradU[celli][c];
            }
        }
    }

    if (!Pstream::parRun())
    {
        return;
    }

    // The stencil cells of this processor's fibers that others own, and
    // this step has not fetched yet: by lattice index, their owner's cell
    const shearBox& box = cloud_.box();
    List<Map<label>> wanted(Pstream::nProcs());
    for (const fiberParticle& p : cloud_)
    {
        for
        (
            const fiberCore::kernelWeight& w
          : kernel_.weights(toEigen(p.position()))
        )
        {
            const labelPair owner(box.owner(w.ijk));
            const label index = box.index(w.ijk);
            if (owner.first() != Pstream::myProcNo() && !remote_.found(index))
            {
                wanted[owner.first()].set(index, owner.second());
            }
        }
    }

    // Send the owners the cells asked for (with the lattice index to file
    // the answer under), and answer the others' with values
    List<DynamicList<labelPair>> asked(Pstream::nProcs());
    forAll(wanted, proci)
    {
        forAllConstIters(wanted[proci], iter)
        {
            asked[proci].append(labelPair(iter.key(), iter.val()));
        }
    }
    labelList from;
    const List<labelPair> questions
    (
        cloud_.halo().sendEach(asked, &from)
    );
    List<DynamicList<Tuple2<label, FixedList<scalar, 12>>>> answers
    (
        Pstream::nProcs()
    );
    forAll(questions, i)
    {
        answers[from[i]].append
        (
            Tuple2<label, FixedList<scalar, 12>>
            (
                questions[i].first(), local_[questions[i].second()]
            )
        );
    }
    for
    (
        const Tuple2<label, FixedList<scalar, 12>>& answer
      : cloud_.halo().sendEach(answers)
    )
    {
        remote_.insert(answer.first(), answer.second());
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
