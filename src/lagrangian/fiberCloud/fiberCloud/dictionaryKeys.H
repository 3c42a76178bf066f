/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    A warning for each keyword of a dictionary that its reader does not
    know: a misspelled optional keyword would otherwise fall back to its
    default without a word.

SourceFiles
    dictionaryKeys.C

\*---------------------------------------------------------------------------*/

#ifndef dictionaryKeys_H
#define dictionaryKeys_H

#include "dictionary.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Warn about the keywords of dict that are not in known, listing those
void warnUnknownKeys(const dictionary& dict, const wordList& known);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
