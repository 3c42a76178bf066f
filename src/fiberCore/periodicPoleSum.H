/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::periodicPoleSum

Description
    The magnetic pole forces (magneticCharges) on fibers in a box periodic
    in x and y between the walls z = zMin, zMax: each fiber sees every
    fiber, itself excluded, at the minimum image and in 'shells' rings of
    periodic copies around it (chosen relative to itself, so that a
    common shift changes nothing), and with wall images (ferromagnetic
    walls, up to 2k + 1 reflections) the images of every fiber and its
    own. A cut-off radius keeps the copies whose centres lie within it
    (a partner's wall images with it, or, cutoffEachImage, each by its own
    centre, which away from the walls lies beyond the cut-off);
    below half the box a cell list finds them among the minimum images,
    and the fibers are stored in the order of its bins.
    A sum may take only the pairs whose centres lie in a range of
    distances (pairRange): near pairs at every sub-step and far pairs
    held over the fluid step add up to the whole sum. With the cell list,
    the actions on many fibers (actionsOn) take each pair once: the
    reaction of one fiber's charges and images on the other's poles
    follows from the same evaluations (a translated image's force
    reversed, a mirrored image's reversed and reflected in z), also
    across processors that each hold some of the fibers.

    The action on a fiber: force, torque about its centre, its share of
    the particle stress (a pair's virial over half the centres'
    separation; an image's force against the wall beyond which it lies,
    over the fiber's distance from that wall; the torque's couple
    stress), the forces of the bottom and the top wall's images, its
    stiffest pole pair (magneticCharges::pairStiffness) and the number of
    pole-pole (Coulomb) evaluations it took.

SourceFiles
    periodicPoleSum.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_periodicPoleSum_H
#define fiberCore_periodicPoleSum_H

#include "magneticCharges.H"
#include "periodicBins.H"

#include <array>
#include <memory>
#include <unordered_map>
#include <vector>

namespace fiberCore
{

//- A fiber as the pole sum sees it
struct magneticFiber
{
    int id;
    vector3 centre;
    vector3 axis;
    double length;
    double diameter;
};


//- What the sum includes
struct poleSumSettings
{
    //- Magnetisation [A/m] and field direction
    double M;
    vector3 eH;

    //- Rings of periodic copies beyond the minimum image
    int shells;

    //- Wall images, up to 2 reflections + 1 reflections
    bool wallImages;
    int reflections;

    //- Radius of the copies' centres kept [m]; 0: all
    double cutoff;

    //- Whether each wall image counts by its own centre (the image of
    //  its fiber's), as a periodic copy does; else with its fiber
    bool cutoffEachImage;
};


//- The pairs a sum takes: those whose centres (of the partner's copy)
//  lie at distances in [inner, outer); outer 0: no bound. A partner's
//  wall images belong to its range, and the fiber's own to the range that
//  starts at 0; with cutoffEachImage each image to the range of its own
//  centre.
struct pairRange
{
    double inner;
    double outer;
};


//- The pole forces' action on a fiber
struct poleAction
{
    vector3 force;
    vector3 torque;
    tensor3 stress;
    std::array<vector3, 2> wallForces;
    double stiffness;
    long evaluations;

    //- No action
    static poleAction zero();

    //- Add another's action: the stiffer pair of the two, the sum of the
    //  rest
    poleAction& operator+=(const poleAction& other);
};


//- The action of the pairs evaluated on one processor on another's fiber
struct poleReaction
{
    int id;
    int processor;
    poleAction action;
};


class periodicPoleSum
{
    //- A fiber's charges, relative to its centre, by pole and kind: the
    //  pole itself, and its wall images below and above the box, mirrored
    //  (the charge reversed) or translated (reached by two reflections)
    static constexpr int real_ = 0;
    static constexpr int nKinds = 5;
    static constexpr int nRanges = 2*nKinds;

    static constexpr int kindOf(bool above, bool mirrored)
    {
        return 1 + 2*above + !mirrored;
    }

    static constexpr bool mirrored(int kind)
    {
        return kind == 1 || kind == 3;
    }

    //- The stress group (0: pair, 1: bottom wall, 2: top wall) of a kind
    //  for the fiber it acts on, and for its partner's reaction (a
    //  translated image's reaction comes from the other side)
    static constexpr int groupOf(int kind)
    {
        return kind == real_ ? 0 : kind < 3 ? 1 : 2;
    }

    static constexpr int reactionGroupOf(int kind)
    {
        return kind == real_ || mirrored(kind) ? groupOf(kind)
          : 3 - groupOf(kind);
    }

    //- The forces of a body's charges on a fiber's two poles: on each
    //  pole, each range's total, the stiffest pair, the evaluations
    struct rangeForces
    {
        std::array<vector3, 2> onPole;
        std::array<vector3, nRanges> ofRange;
        double stiffness;
        long evaluations;
    };

    //- The cell list's bins are a cut-off over binReach wide (or a
    //  fiber's share of the box, where that is wider), and a fiber's
    //  partners lie within binReach bins of its own
    static constexpr int binReach = 2;


    // Private data

        poleSumSettings settings_;

        //- Box origin and sides: periodic in x and y, walls at the ends
        //  of z
        vector3 origin_;
        vector3 L_;

        //- The fibers, ordered by their bin of the cell list (if there is
        //  one), so that neighbours lie together in memory
        std::vector<magneticFiber> fibers_;

        //- Every fiber's charges relative to its centre, in one array:
        //  range r (pole r/nKinds, kind r%nKinds) of fiber j from
        //  first_[nRanges j + r] to the next; and each one's shift in z
        //  from the fiber's centre to its copy's (0 for the real poles)
        std::vector<magneticPole> sources_;
        std::vector<double> shifts_;
        std::vector<std::size_t> first_;

        //- The real poles apart, two a fiber (relative to its centre):
        //  the pairs beyond the images' reach read these alone
        std::vector<magneticPole> realPoles_;

        //- A fiber's place in fibers_, by id
        std::unordered_map<int, std::size_t> indexOf_;

        //- Cell list over the fibers, for a cut-off below half the box:
        //  the fibers of bin b from binStart_[b] to binStart_[b + 1]
        std::unique_ptr<periodicBins> bins_;
        std::vector<std::size_t> binStart_;

        //- Room for setFibers' count of the fibers into their bins: each
        //  fiber's bin, and each bin's next place
        std::vector<std::size_t> binOfFiber_;
        std::vector<std::size_t> binFill_;

        //- The bin of the fiber at each place of fibers_
        std::vector<std::size_t> binOfPlace_;

        //- The bins' smallest size asked for when they were made
        double binSize_;

        //- Where the fibers are spread over processors: each one's (in
        //  the order of fibers_; empty: not spread), and this one
        std::vector<int> processor_;
        int me_;

        //- Room for a fiber's wall images, kept between fibers
        mutable std::vector<magneticPole> images_;

        //- Room for pairsOnce's actions and flags over all fibers, kept
        //  between calls (zero and unset outside a call)
        mutable std::vector<poleAction> all_;
        mutable std::vector<char> wanted_;
        mutable std::vector<char> reacted_;

        //- Room for pairsOnce's count of the wanted fibers in each bin
        //  (zero outside a call)
        mutable std::vector<std::size_t> wantedInBin_;


    // Private member functions

        double zMin() const { return origin_(2); }
        double zMax() const { return origin_(2) + L_(2); }

        //- Append the charges of a fiber relative to its centre by pole
        //  and kind: its poles if real, and with wall images their images
        void addSourcesOf
        (
            const magneticFiber& f,
            bool real,
            std::vector<magneticPole>& sources,
            std::vector<double>& shifts,
            std::vector<std::size_t>& first
        ) const;

        //- Separation d shifted along x and y to the nearest image
        vector3 minimumImage(const vector3& d) const;

        //- Whether separation d lies in range
        static inline bool inRange(const vector3& d, const pairRange& range);

        //- The forces on poles (balls of the radius) of the charge ranges
        //  that begin at first (first[0] to first[nRanges]) in sources,
        //  carried by a body centred at d from the centre; with a range,
        //  only the charges whose copies' centres lie in it
        void forcesOf
        (
            const std::array<magneticPole, 2>& poles,
            double radius,
            const magneticPole* sources,
            const double* shifts,
            const std::size_t* first,
            const vector3& centre,
            const vector3& d,
            const pairRange* range,
            rangeForces& forces
        ) const;

        //- Add fiber j's real poles alone at separation d from f, and to
        //  reaction (if given) their reaction on j
        void addRealPair
        (
            const magneticFiber& f,
            const std::array<magneticPole, 2>& poles,
            std::size_t j,
            const vector3& d,
            poleAction& action,
            poleAction* reaction
        ) const;

        //- Whether any wall image of a fiber at separation d from centre
        //  may lie in range (both in the box)
        bool imagesReach
        (
            const vector3& centre,
            const vector3& d,
            const pairRange& range
        ) const;

        //- Add the forces of a body centred at c to the action on f
        void addTo
        (
            const magneticFiber& f,
            const std::array<magneticPole, 2>& poles,
            const rangeForces& forces,
            const vector3& c,
            poleAction& action
        ) const;

        //- Add to the action on fiber j, at separation d from the fiber
        //  the forces act on, the reaction: the forces of that fiber's
        //  charges and images on j's poles
        void addReaction
        (
            std::size_t j,
            const rangeForces& forces,
            const vector3& d,
            poleAction& action
        ) const;

        //- Add a pair's stress (over the lever) and its images' (over the
        //  fiber's distances from the walls), and the wall forces
        void addStress
        (
            const magneticFiber& f,
            const vector3& lever,
            const std::array<vector3, 3>& ofGroup,
            poleAction& action
        ) const;

        //- Add fiber j's sources at separation d from f (those whose
        //  copies lie in range, if given), and to reaction (if given) the
        //  reaction on j
        void addPair
        (
            const magneticFiber& f,
            const std::array<magneticPole, 2>& poles,
            std::size_t j,
            const vector3& d,
            const pairRange* range,
            poleAction& action,
            poleAction* reaction
        ) const;

        //- The same for the sources in range
        inline void addPartner
        (
            const magneticFiber& f,
            const std::array<magneticPole, 2>& poles,
            std::size_t j,
            const vector3& d,
            const pairRange& range,
            poleAction& action,
            poleAction* reaction
        ) const;

        //- Add the action of f's own wall images in range
        void addOwnImages
        (
            const magneticFiber& f,
            const std::array<magneticPole, 2>& poles,
            const pairRange& range,
            poleAction& action
        ) const;


        //- actionsOn, the pairs of processors' fibers shared or not
        std::vector<poleAction> pairsOnce
        (
            const std::vector<int>& ids,
            const pairRange& range,
            const bool shared,
            std::vector<poleReaction>& reactions
        ) const;


public:

    // Constructors

        periodicPoleSum
        (
            const poleSumSettings& settings,
            const vector3& origin,
            const vector3& L
        );


    // Member functions

        //- Every fiber of the box, for the sums that follow
        void setFibers(const std::vector<magneticFiber>& fibers);

        //- This processor's fibers and the others' near them, with each
        //  one's processor (in the same order) and this one's: the pairs
        //  of two processors' fibers are shared between the two
        //  (actionsOn)
        void setFibers
        (
            const std::vector<magneticFiber>& fibers,
            const std::vector<int>& processors,
            const int me
        );

        //- The action on fiber f (one of them, by id) of the others and
        //  of the images whose centres lie in range: within the cut-off,
        //  {0, settings.cutoff}; all, {0, 0}. A cell list serves ranges
        //  within a cut-off below half the box.
        poleAction actionOn
        (
            const magneticFiber& f,
            const pairRange& range
        ) const;

        //- The same for the fibers of the given (distinct) ids, in their
        //  order: each pair of two of them summed once (both actions from
        //  one evaluation) where the cell list serves the range, else fiber
        //  by fiber; ids ordered by position keep the cache warm
        std::vector<poleAction> actionsOn
        (
            const std::vector<int>& ids,
            const pairRange& range
        ) const;

        //- Where the fibers are spread over processors, ids all of this
        //  one's: each pair once over all processors. A pair of this
        //  processor's fiber and another's is evaluated on the one the
        //  parity of their ids chooses, which keeps the other fiber's
        //  action as a reaction (added to reactions, for its processor);
        //  the actions returned lack the pairs evaluated on the others,
        //  whose reactions they send. Fiber by fiber where the cell list
        //  does not serve the range.
        std::vector<poleAction> actionsOn
        (
            const std::vector<int>& ids,
            const pairRange& range,
            std::vector<poleReaction>& reactions
        ) const;

        //- Whether the fibers are spread over processors (setFibers)
        bool shared() const { return !processor_.empty(); }
};


} // End namespace fiberCore

#endif

// ************************************************************************* //
