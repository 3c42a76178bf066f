/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::periodicBins

Description
    Cell list for neighbour searches in a box that is periodic in some
    directions: points go into bins at least minBinSize wide, and a query
    visits the points of the bins around a point (27, fewer when a
    direction has under three bins, each bin once), so every point within
    minBinSize is found in O(1) per query. minimumImage() gives the
    periodic separation nearest to zero.

SourceFiles
    periodicBins.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_periodicBins_H
#define fiberCore_periodicBins_H

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace fiberCore
{

class periodicBins
{
    // Private data

        Eigen::Vector3d origin_;
        Eigen::Vector3d L_;
        std::array<bool, 3> periodic_;
        std::array<int, 3> n_;
        Eigen::Vector3d binSize_;

        //- Point ids per bin
        std::vector<std::vector<int>> bins_;


    // Private member functions

        //- Bin coordinate of p in direction d (clamped if not periodic)
        int coordinate(const Eigen::Vector3d& p, int d) const;


public:

    //- Most bins made; larger bins keep the memory bounded for sparse sets
    static constexpr double maxBins = 1 << 22;

    //- Largest reach of forBinsAround
    static constexpr int maxReach = 4;


    // Constructors

        periodicBins
        (
            const Eigen::Vector3d& origin,
            const Eigen::Vector3d& L,
            double minBinSize,
            const std::array<bool, 3>& periodic
        );


    // Member functions

        //- Empty the bins and make them at least minBinSize wide (the
        //  bins' room kept where their number is unchanged)
        void resize(double minBinSize);

        void insert(int id, const Eigen::Vector3d& p);

        //- The bin p falls in, as an index over all bins
        std::size_t binOf(const Eigen::Vector3d& p) const;

        //- Ids of the points in the bins around p
        std::vector<int> neighbours(const Eigen::Vector3d& p) const;

        //- The same into ids (its room reused)
        void neighbours
        (
            const Eigen::Vector3d& p,
            std::vector<int>& ids
        ) const;

        //- The number of bins
        std::size_t size() const { return bins_.size(); }

        //- The ids in a bin (as binOf gives it)
        const std::vector<int>& bin(const std::size_t i) const
        {
            return bins_[i];
        }

        //- The narrowest bin's width among the directions split into more
        //  than one bin (a single bin, which may be narrower than asked,
        //  holds its whole direction); with none, infinite
        double smallestBinSize() const;

        //- Visit the bins within reach bins of p's in each direction:
        //  visit(bin, shift), a bin (as binOf gives it) and the periodic
        //  shift that brings its points next to p. A bin is visited once
        //  per shift (more than once where a periodic direction has fewer
        //  than 2 reach + 1 bins); every point within reach times the bin
        //  size of p is found at its nearest image. With a radius > 0,
        //  the bins whose points all lie farther than it from p (at that
        //  shift) are left out.
        template<class Visitor>
        void forBinsAround
        (
            const Eigen::Vector3d& p,
            int reach,
            const Visitor& visit,
            double radius = 0
        ) const;

        //- Separation d shifted by periods to the nearest image
        Eigen::Vector3d minimumImage(const Eigen::Vector3d& d) const;
};


} // End namespace fiberCore


// * * * * * * * * * * * * * * Template Functions  * * * * * * * * * * * * * //

template<class Visitor>
void fiberCore::periodicBins::forBinsAround
(
    const Eigen::Vector3d& p,
    const int reach,
    const Visitor& visit,
    const double radius
) const
{
    // In each direction the bins within reach, their shifts, and the
    // squared gap from p to the bin (its points, unwrapped by the shift,
    // lie in [origin + i h, origin + (i + 1) h), the bins at a wall's end
    // extended beyond it, where points past the wall are clamped)
    if (reach > maxReach)
    {
        throw std::invalid_argument("periodicBins: reach beyond maxReach");
    }
    struct binAround
    {
        int bin;
        double shift;
        double gap2;
    };
    std::array<std::array<binAround, 2*maxReach + 1>, 3> around;
    std::array<int, 3> count{0, 0, 0};
    for (int d = 0; d < 3; ++d)
    {
        const int c = coordinate(p, d);
        for (int i = c - reach; i <= c + reach; ++i)
        {
            const int wrapped = ((i % n_[d]) + n_[d]) % n_[d];
            if (!periodic_[d] && i != wrapped)
            {
                continue;
            }
            const double lower = origin_(d) + i*binSize_(d);
            const double gap =
                !periodic_[d] && (i == 0 || i == n_[d] - 1)
              ? 0
              : std::max({lower - p(d), p(d) - lower - binSize_(d), 0.0});
            around[d][count[d]++] =
            {
                wrapped, periodic_[d] ? L_(d)*((i - wrapped)/n_[d]) : 0,
                gap*gap
            };
        }
    }
    // Left out: bins beyond the radius by more than the round-off of a
    // point's bin
    const double beyond =
        radius > 0
      ? radius*radius*(1 + 1e-8)
      : std::numeric_limits<double>::max();
    for (int k = 0; k < count[2]; ++k)
    {
        for (int j = 0; j < count[1]; ++j)
        {
            const double gap2 = around[1][j].gap2 + around[2][k].gap2;
            const std::size_t row =
                std::size_t(n_[0])*(around[1][j].bin
              + std::size_t(n_[1])*around[2][k].bin);
            for (int i = 0; i < count[0]; ++i)
            {
                if (gap2 + around[0][i].gap2 > beyond)
                {
                    continue;
                }
                visit
                (
                    around[0][i].bin + row,
                    Eigen::Vector3d
                    (
                        around[0][i].shift, around[1][j].shift,
                        around[2][k].shift
                    )
                );
            }
        }
    }
}

#endif

// ************************************************************************* //
