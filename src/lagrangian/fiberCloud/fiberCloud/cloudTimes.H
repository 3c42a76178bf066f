/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::cloudTimes

Description
    Where the cloud's time goes, by component: the magnetic and contact
    updates (pairs, images, bins), the fibers' solves (sampling the flow,
    the laws, the 6x6 systems, the deposits), the particle tracking, and
    the rest (coupling exchange, stress and history output). Each step's
    seconds and the run's shares so far, for the log: which term costs
    what.

SourceFiles
    cloudTimes.C

\*---------------------------------------------------------------------------*/

#ifndef cloudTimes_H
#define cloudTimes_H

#include "clockValue.H"
#include "FixedList.H"
#include "Ostream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class cloudTimes
{
public:

    enum component { magnetic, contacts, fiberSolves, tracking, rest };

    static constexpr label nComponents = 5;


private:

    // Private data

        FixedList<scalar, nComponents> step_;
        FixedList<scalar, nComponents> run_;


public:

    // Constructors

        cloudTimes();


    // Member functions

        //- Run f, adding its time to the component
        template<class Function>
        void time(const component c, Function&& f)
        {
            const clockValue start(clockValue::now());
            f();
            step_[c] += double(start.elapsed());
        }

        //- Start a new step's times
        void newStep();

        //- End the step that took total seconds: the rest is what the
        //  components did not take; the run's totals add the step's
        void finishStep(const scalar total);

        //- The step's seconds by component, and the run's shares
        void report(Ostream& os) const;
};


} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
