/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::fiberSubmodel

Description
    What every fiberCloud submodel base has: the cloud it serves. The macro
    defineFiberSubmodel(Base), used in namespace Foam, defines a base's type
    name, its run-time selection table and its selector Base::New(dict,
    cloud), which picks the dictionary's 'type' (selectSubmodel.H).

\*---------------------------------------------------------------------------*/

#ifndef fiberSubmodel_H
#define fiberSubmodel_H

#include "selectSubmodel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberCloud;

/*---------------------------------------------------------------------------*\
                        Class fiberSubmodel Declaration
\*---------------------------------------------------------------------------*/

class fiberSubmodel
{
protected:

    // Protected Data

        const fiberCloud& cloud_;


public:

    // Constructors

        explicit fiberSubmodel(const fiberCloud& cloud)
        :
            cloud_(cloud)
        {}
};


#define defineFiberSubmodel(Base)                                             \
    defineTypeNameAndDebug(Base, 0);                                          \
    defineRunTimeSelectionTable(Base, dictionary);                            \
                                                                              \
    autoPtr<Base> Base::New(const dictionary& dict, const fiberCloud& cloud)  \
    {                                                                         \
        return selectSubmodel<Base>(dict, cloud);                             \
    }                                                                         \
                                                                              \
    Base::Base(const dictionary&, const fiberCloud& cloud)                    \
    :                                                                         \
        fiberSubmodel(cloud)                                                  \
    {}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
