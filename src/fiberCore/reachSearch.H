/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::reachSearch

Description
    The pairs of points within reach of each other, each point i with its
    own reach e_i: a pair is within reach where its periodic separation is
    below max(floor, base + e_i + e_j). A cell list (periodicBins) sized for
    the pairs of points that reach no farther than the typical point (the
    typicalQuantile of the reaches; all of them where the farthest would
    widen the bins by at most `widening`), and no narrower than a
    maxReach-th of the farthest search, finds those in the 27 bins; each
    point that reaches farther searches the bins around it as far as it
    reaches, for the points it reaches and those that reach it (one that
    is not wanted, in the bins that hold a wanted point only). So a few
    far-reaching points (a fast fiber, a spinning one) widen their own
    search only, not every point's.

    candidates(i) lists each point j != i within reach of i once (and,
    from the bins, points farther off too: a superset).

SourceFiles
    reachSearch.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_reachSearch_H
#define fiberCore_reachSearch_H

#include "periodicBins.H"

#include <utility>
#include <vector>

namespace fiberCore
{

class reachSearch
{
    // Private data

        //- The points, and whether each reaches beyond the typical one
        std::vector<Eigen::Vector3d> points_;

        //- The typical and the farthest reach
        std::pair<double, double> reach_;

        std::vector<bool> far_;

        periodicBins bins_;

        //- For each wanted point, the far-reaching points it is within reach
        //  of; for a wanted far-reaching point, every point within reach
        std::vector<std::vector<int>> reachedBy_;

        //- Room for a search's flags: the bins that hold a wanted point,
        //  and the far-reaching point that last saw each point
        std::vector<bool> holdsWanted_;
        std::vector<int> seen_;


    // Private member functions

        //- The typical reach and the farthest (the farthest for both where
        //  bins for it are at most widening times as wide)
        static std::pair<double, double> typicalAndFarthest
        (
            const std::vector<double>& reaches,
            double floor,
            double base
        );

        //- The bins' width for the points that reach no farther than the
        //  typical one
        static double typicalBinSize
        (
            double floor,
            double base,
            const std::pair<double, double>& reach
        );


public:

    //- The quantile of the reaches that sets the bins
    static constexpr double typicalQuantile = 0.9;

    //- The most the farthest point may widen the bins by, rather than
    //  search beyond them
    static constexpr double widening = 1.25;


    // Constructors

        //- The points, their reaches, and which points want candidates
        reachSearch
        (
            const Eigen::Vector3d& origin,
            const Eigen::Vector3d& L,
            const std::array<bool, 3>& periodic,
            double floor,
            double base,
            const std::vector<Eigen::Vector3d>& points,
            const std::vector<double>& reaches,
            const std::vector<bool>& wanted
        );


    // Member functions

        //- Search again, in the same box, with new points (the room of the
        //  last search reused)
        void search
        (
            double floor,
            double base,
            const std::vector<Eigen::Vector3d>& points,
            const std::vector<double>& reaches,
            const std::vector<bool>& wanted
        );

        //- The points that may be within reach of wanted point i
        std::vector<int> candidates(int i) const;

        //- The same into ids (its room reused)
        void candidates(int i, std::vector<int>& ids) const;

        //- Separation d shifted by periods to the nearest image
        Eigen::Vector3d minimumImage(const Eigen::Vector3d& d) const
        {
            return bins_.minimumImage(d);
        }

        //- Whether point i reaches beyond the bins' neighbours
        bool far(const int i) const { return far_[i]; }
};


} // End namespace fiberCore

#endif

// ************************************************************************* //
