/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    Run-time selection of a fiberCloud submodel: the sub-dictionary's
    'type' picks a constructor from the base class's dictionary table; an
    unknown name stops with the dictionary, the keyword and the valid names.

\*---------------------------------------------------------------------------*/

#ifndef selectSubmodel_H
#define selectSubmodel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "error.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class Base, class... Args>
autoPtr<Base> selectSubmodel(const dictionary& dict, Args&&... args)
{
    const word modelType(dict.get<word>("type"));

    auto cstrIter = Base::dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            Base::typeName,
            modelType,
            *Base::dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    Info<< "    " << dict.dictName() << ": " << modelType << endl;

    return autoPtr<Base>(cstrIter()(dict, std::forward<Args>(args)...));
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
