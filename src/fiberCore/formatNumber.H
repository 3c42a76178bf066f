/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    A number for an error message, in the shortest general format (1e-05,
    not 0.000010).

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_formatNumber_H
#define fiberCore_formatNumber_H

#include <sstream>
#include <string>

namespace fiberCore
{

inline std::string formatNumber(const double x)
{
    std::ostringstream os;
    os.precision(6);
    os << x;
    return os.str();
}

} // End namespace fiberCore

#endif

// ************************************************************************* //
