/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::fiberHistory

Description
    Time history of chosen fibers, every few time steps, to
    postProcessing/<cloud>/<startTime>/fiberHistory.dat, one line per fiber
    and time: t, fiberId, centre, axis, U, omega (columns named in the
    header). Full precision, so that trajectories can be compared between
    runs. A restarted run appends to a new file under its start time.

    \verbatim
        history
        {
            fibers      (0 1 2);    // fiber ids; 'all' for every fiber
            interval    1;          // every n-th time step
        }
    \endverbatim

SourceFiles
    fiberHistory.C

\*---------------------------------------------------------------------------*/

#ifndef fiberHistory_H
#define fiberHistory_H

#include "dictionary.H"
#include "OFstream.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberCloud;

/*---------------------------------------------------------------------------*\
                         Class fiberHistory Declaration
\*---------------------------------------------------------------------------*/

class fiberHistory
{
    // Private Data

        const fiberCloud& cloud_;

        //- Fiber ids to record; empty: all
        labelHashSet ids_;

        label interval_;

        //- Output file (master only)
        autoPtr<OFstream> file_;


public:

    // Constructors

        fiberHistory(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        //- Record the chosen fibers if this step is due
        void record();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
