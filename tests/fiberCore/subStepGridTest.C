// The sub-steps fibers that ask for their own counts share

#include "subStepGrid.H"

#include <gtest/gtest.h>

using namespace fiberCore;

namespace
{

// asking[c] fibers ask for c sub-steps
std::vector<int> asking(const std::vector<std::pair<int, int>>& counts)
{
    int largest = 0;
    for (const auto& c : counts)
    {
        largest = std::max(largest, c.first);
    }
    std::vector<int> result(largest + 1, 0);
    for (const auto& c : counts)
    {
        result[c.first] += c.second;
    }
    return result;
}

} // End anonymous namespace


// Each fiber solves at the largest multiple of the sub-step within its
// limit: on 74 sub-steps one that asks for 37 solves 37 times, one that
// asks for 38 every sub-step, one that asks for 20 every third (25 times)
TEST(subStepGrid, solvesAtTheLargestMultipleWithinItsLimit)
{
    EXPECT_EQ(solvesOn(asking({{37, 1}}), 74), 37);
    EXPECT_EQ(solvesOn(asking({{38, 1}}), 74), 74);
    EXPECT_EQ(solvesOn(asking({{20, 1}}), 74), 25);
    EXPECT_EQ(solvesOn(asking({{37, 10}, {55, 2}}), 55), 12*55);
}

// A few stiff fibers among fibers that mostly need no sub-steps: the
// sub-steps go to the median count's multiple, the stiff fibers take them
// all and the rest their own 37 (a third fewer solves than all at the
// stiffest's 55, at 74/55 of the cost of moving every fiber)
TEST(subStepGrid, fewStiffFibersTakeTheFinerSubSteps)
{
    const std::vector<int> a(asking({{37, 990}, {55, 10}}));
    EXPECT_EQ(sharedSubSteps(a, 55, 100, 2000, 0.2), 74);
    EXPECT_LT(solvesOn(a, 74), 0.7*solvesOn(a, 55));
    // Not beyond the most sub-steps allowed
    EXPECT_EQ(sharedSubSteps(a, 55, 73, 2000, 0.2), 55);
    // Nor where moving every fiber costs more than the solves saved
    EXPECT_EQ(sharedSubSteps(a, 55, 100, 10000, 0.2), 55);
}

// Where every fiber asks for the stiffest's count, or half the fibers are
// stiff, they stay the stiffest's
TEST(subStepGrid, keepsTheStiffestsCountWhereFinerSavesLittle)
{
    EXPECT_EQ(sharedSubSteps(asking({{37, 1000}}), 37, 100, 2000, 0.2), 37);
    EXPECT_EQ
    (
        sharedSubSteps(asking({{37, 500}, {55, 500}}), 55, 100, 2000, 0.2),
        55
    );
    EXPECT_EQ(sharedSubSteps(std::vector<int>(56, 0), 55, 100, 2000, 0.2),
        55);
}
