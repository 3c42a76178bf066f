/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::contactModels::noContact

Description
    No contacts: fibers pass through each other; the cloud keeps their ends
    off the walls geometrically.

SourceFiles
    noContact.C

\*---------------------------------------------------------------------------*/

#ifndef noContact_H
#define noContact_H

#include "contactModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactModels
{

/*---------------------------------------------------------------------------*\
                          Class noContact Declaration
\*---------------------------------------------------------------------------*/

class noContact
:
    public contactModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noContact(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual bool walls() const
        {
            return false;
        }

        virtual scalar maxDeltaT() const
        {
            return GREAT;
        }

        virtual void update(bool)
        {}

        virtual scalar stepLimit(const fiberParticle&) const
        {
            return GREAT;
        }

        virtual void addTo
        (
            const fiberParticle&,
            fiberCore::fiberMotionSystem&,
            const scalar
        ) const
        {}

        virtual scalar frictionRatio
        (
            const fiberCore::vector3&,
            const fiberCore::vector3&
        ) const
        {
            return 0;
        }

        virtual contactAction action
        (
            const fiberCore::vector3&,
            const fiberCore::vector3&
        ) const
        {
            return contactAction
            {
                fiberCore::tensor3::Zero(), FixedList<vector, 2>(Zero), Zero
            };
        }

        virtual void report() const
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
