/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "dictionaryKeys.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::warnUnknownKeys(const dictionary& dict, const wordList& known)
{
    const wordHashSet allowed(known);
    string names;
    for (const word& key : known)
    {
        names += ' ' + key;
    }
    for (const entry& e : dict)
    {
        if (!allowed.found(e.keyword()) && e.keyword() != "FoamFile")
        {
            IOWarningInFunction(dict)
                << "keyword " << e.keyword() << " is unknown here and"
                << " ignored (misspelled?); known:" << names.c_str() << endl;
        }
    }
}


// ************************************************************************* //
