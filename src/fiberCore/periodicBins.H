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

#include <array>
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


    // Constructors

        periodicBins
        (
            const Eigen::Vector3d& origin,
            const Eigen::Vector3d& L,
            double minBinSize,
            const std::array<bool, 3>& periodic
        );


    // Member functions

        void insert(int id, const Eigen::Vector3d& p);

        //- Ids of the points in the bins around p
        std::vector<int> neighbours(const Eigen::Vector3d& p) const;

        //- Separation d shifted by periods to the nearest image
        Eigen::Vector3d minimumImage(const Eigen::Vector3d& d) const;
};


} // End namespace fiberCore

#endif

// ************************************************************************* //
