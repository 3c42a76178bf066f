/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberHistory.H"
#include "fiberRecord.H"
#include "fiberCloud.H"
#include "SortableList.H"
#include "dictionaryKeys.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberHistory::fiberHistory
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    cloud_(cloud),
    interval_(dict.getOrDefault<label>("interval", 1))
{
    warnUnknownKeys(dict, {"fibers", "interval"});
    if (interval_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "interval " << interval_ << " must be at least 1"
            << exit(FatalIOError);
    }
    const ITstream& fibers = dict.lookup("fibers");
    if (!(fibers.size() == 1 && fibers[0].isWord()
       && fibers[0].wordToken() == "all"))
    {
        ids_.insert(dict.get<labelList>("fibers"));

        // Every id must be a fiber of the cloud
        labelHashSet found;
        for (const fiberParticle& p : cloud)
        {
            if (ids_.found(p.id()))
            {
                found.insert(p.id());
            }
        }
        reduce(found, bitOrOp<labelHashSet>());
        if (found.size() != ids_.size())
        {
            labelHashSet missing(ids_);
            missing.erase(found);
            FatalIOErrorInFunction(dict)
                << "fibers:";
            for (const label id : missing.sortedToc())
            {
                FatalIOError<< ' ' << id;
            }
            FatalIOError
                << " are not in the cloud, whose " << cloud.nFibers()
                << " fibers have ids 0 to " << cloud.nFibers() - 1
                << exit(FatalIOError);
        }
    }

    if (Pstream::master())
    {
        const Time& runTime = cloud.mesh().time();
        const fileName dir
        (
            runTime.globalPath()/"postProcessing"/cloud.name()
           /runTime.timeName()
        );
        mkDir(dir);
        file_.reset(new OFstream(dir/"fiberHistory.dat"));
        file_().precision(17);
        file_()
            << "# t fiberId x y z axis_x axis_y axis_z U_x U_y U_z"
            << " omega_x omega_y omega_z" << nl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberHistory::record()
{
    if (cloud_.mesh().time().timeIndex() % interval_ != 0)
    {
        return;
    }

    // The chosen fibers' rows: id, centre, axis, U, omega
    List<List<fiberRecord>> procRows(Pstream::nProcs());
    DynamicList<fiberRecord> rows;
    for (const fiberParticle& p : cloud_)
    {
        if (ids_.empty() || ids_.found(p.id()))
        {
            rows.append(fiberRecord(p));
        }
    }
    procRows[Pstream::myProcNo()] = rows;
    Pstream::gatherList(procRows);

    if (Pstream::master())
    {
        const List<fiberRecord> all
        (
            ListListOps::combine<List<fiberRecord>>
            (
                procRows, accessOp<List<fiberRecord>>()
            )
        );
        SortableList<label> order(all.size());
        forAll(all, i)
        {
            order[i] = all[i].id;
        }
        order.sort();
        const scalar t = cloud_.mesh().time().value();
        for (const label i : order.indices())
        {
            const fiberRecord& r = all[i];
            file_() << t << ' ' << r.id;
            for (const vector& v : {r.centre, r.axis, r.U, r.omega})
            {
                file_() << ' ' << v.x() << ' ' << v.y() << ' ' << v.z();
            }
            file_() << nl;
        }
        file_().flush();
    }
}


// ************************************************************************* //
