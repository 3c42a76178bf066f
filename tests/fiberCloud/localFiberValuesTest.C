/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Application
    localFiberValuesTest

Description
    Test of localFiberValues, the models' per-fiber values by place: the
    values an update set are read back at their places; reading one at a
    place another fiber holds, beyond the update's places, or not set at
    this update (a value of the update before) stops with the values'
    name, and leaves the values readable. Prints each check and exits
    non-zero on a failure (ctest unit.localFiberValues).

\*---------------------------------------------------------------------------*/

#include "localFiberValues.H"
#include "IOstreams.H"

#include <functional>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main()
{
    FatalError.throwExceptions();
    label failures = 0;
    auto check = [&failures](const char* what, const bool passed)
    {
        failures += !passed;
        Info<< "localFiberValuesTest: " << what
            << (passed ? " PASS" : " FAIL") << endl;
    };
    // Whether reading stops, naming the values
    auto stops = [](const std::function<void()>& read)
    {
        try
        {
            read();
        }
        catch (const error& e)
        {
            return e.message().find("test actions") != std::string::npos;
        }
        return false;
    };

    localFiberValues<scalar> values("test actions");
    const labelList ids({10, 42, 7});
    values.newUpdate(ids.size());
    forAll(ids, place)
    {
        values.set(place, ids[place]) = 0.5*ids[place];
    }
    bool readBack = true;
    forAll(ids, place)
    {
        readBack = readBack && values.at(place, ids[place]) == 0.5*ids[place];
    }
    check("an update's values read back at their places", readBack);
    check
    (
        "a place another fiber holds stops",
        stops([&]{ values.at(1, 10); })
    );
    check
    (
        "places beyond the update's stop, read or set",
        stops([&]{ values.at(3, 10); }) && stops([&]{ values.at(-1, 10); })
     && stops([&]{ values.set(3, 13); })
    );

    // The next update sets only the first fiber: the others' values are
    // of the update before
    values.newUpdate(ids.size());
    values.set(0, ids[0]) = 1;
    check
    (
        "a value the update before set stops",
        stops([&]{ values.at(1, ids[1]); })
     && stops([&]{ values.at(2, ids[2]); })
    );
    check("the value this update set reads", values.at(0, ids[0]) == 1);

    Info<< "localFiberValuesTest: " << failures << " failures" << endl;
    return failures > 0;
}


// ************************************************************************* //
