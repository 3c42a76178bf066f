/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::localFiberValues

Description
    A model's values for the local fibers at an update, by each fiber's
    place among the cloud's records of the sub-step (fiberParticle::place):
    an array read in the records' order, where a table by id looks each
    fiber up at random in memory. Each value keeps the fiber's id and the
    update that set it; reading a fiber's value that this update did not
    set (a fiber not wanted at it, or one whose place another holds) stops
    with the model's name. The entries keep their room from update to
    update.

\*---------------------------------------------------------------------------*/

#ifndef localFiberValues_H
#define localFiberValues_H

#include "DynamicList.H"
#include "error.H"
#include "fiberParticle.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class localFiberValues Declaration
\*---------------------------------------------------------------------------*/

template<class Type>
class localFiberValues
{
    // Private Data

        //- A fiber's value, its id and the update that set it
        struct entry
        {
            label id = -1;
            label update = -1;
            Type value;
        };

        //- What the values are, for the error
        const char* name_;

        DynamicList<entry> entries_;

        //- The present update
        label update_;


public:

    // Constructors

        //- Construct empty, the values named for the error
        explicit localFiberValues(const char* name)
        :
            name_(name),
            update_(0)
        {}


    // Member Functions

        //- Begin an update over n local fibers
        void newUpdate(const label n)
        {
            ++update_;
            entries_.setSize(n);
        }

        //- The value of the fiber with the given id at the given place,
        //  set at this update; stop if the place is not among the update's
        Type& set(const label place, const label id)
        {
            if (place < 0 || place >= entries_.size())
            {
                FatalErrorInFunction
                    << "fiber " << id << " sets its " << name_
                    << " at place " << place << " of " << entries_.size()
                    << exit(FatalError);
            }
            entry& e = entries_[place];
            e.id = id;
            e.update = update_;
            return e.value;
        }

        //- The value this update set for the fiber of the given id at the
        //  given place; stop if it set none
        const Type& at(const label place, const label id) const
        {
            if
            (
                place < 0 || place >= entries_.size()
             || entries_[place].id != id
             || entries_[place].update != update_
            )
            {
                FatalErrorInFunction
                    << "fiber " << id << " asks for its " << name_
                    << " at a sub-step whose update did not set them"
                    << exit(FatalError);
            }
            return entries_[place].value;
        }

        //- The value this update set for fiber p
        const Type& operator[](const fiberParticle& p) const
        {
            return at(p.place(), p.id());
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
