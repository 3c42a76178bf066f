/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    Log lines at 6 significant digits, while fields and data files keep
    controlDict's writePrecision: Time sets the log's precision from
    writePrecision too (at start-up and when it re-reads controlDict), so
    the solvers call readableLog() after creating Time and every step.
    fullPrecisionLog keeps the log at full precision for its scope, for
    lines whose figures are checked to round-off.

\*---------------------------------------------------------------------------*/

#ifndef logPrecision_H
#define logPrecision_H

#include "IOstreams.H"

#include <limits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Significant digits of the log's lines
constexpr int logDigits = 6;


//- Set the log streams to logDigits
inline void readableLog()
{
    Sout.precision(logDigits);
    Pout.precision(logDigits);
}


//- The log at full precision while in scope
class fullPrecisionLog
{
    int digits_;

public:

    fullPrecisionLog()
    :
        digits_(Sout.precision(std::numeric_limits<double>::max_digits10))
    {}

    ~fullPrecisionLog()
    {
        Sout.precision(digits_);
    }

    fullPrecisionLog(const fullPrecisionLog&) = delete;
    void operator=(const fullPrecisionLog&) = delete;
};


} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
