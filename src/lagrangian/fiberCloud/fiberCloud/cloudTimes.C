/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "cloudTimes.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const char* const componentNames[] =
{
    "magnetic", "contacts", "fiber solves", "tracking", "coupling and output"
};

static_assert
(
    sizeof(componentNames)/sizeof(componentNames[0])
 == Foam::cloudTimes::nComponents,
    "a name for each component"
);

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cloudTimes::cloudTimes()
:
    step_(Zero),
    run_(Zero)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cloudTimes::newStep()
{
    step_ = Zero;
}


void Foam::cloudTimes::finishStep(const scalar total)
{
    scalar components = 0;
    for (label c = 0; c < rest; ++c)
    {
        components += step_[c];
    }
    step_[rest] = max(total - components, 0);
    forAll(step_, c)
    {
        run_[c] += step_[c];
    }
}


void Foam::cloudTimes::report(Ostream& os) const
{
    scalar total = VSMALL;
    for (const scalar seconds : run_)
    {
        total += seconds;
    }
    const int precision = os.precision(3);
    os  << "fiberCloud: times [s] (the run's share so far)";
    forAll(step_, c)
    {
        os  << (c ? ", " : ": ") << componentNames[c] << ' ' << step_[c]
            << " (" << label(std::round(100*run_[c]/total)) << " %)";
    }
    os  << endl;
    os.precision(precision);
}


// ************************************************************************* //
