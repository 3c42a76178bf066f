/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::coxEquivalence

Description
    Cox's hydrodynamic equivalence of a cylinder (length l, diameter D,
    aspect ratio rc = l/D) and a prolate spheroid of the same length
    2a = l and diameter 2b = D sqrt(ln rc)/1.24, so that

        re = a/b = 1.24 rc/sqrt(ln rc).

    The relation matches the Jeffery period of slender cylinders; it has a
    minimum (re = 2.89 at rc = 1.65) and is meaningless below rc = 3, so
    such fibers are refused.

SourceFiles
    coxEquivalence.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_coxEquivalence_H
#define fiberCore_coxEquivalence_H

namespace fiberCore
{

struct coxEquivalence
{
    //- Smallest cylinder aspect ratio l/D accepted
    static constexpr double minCylinderAspectRatio = 3;

    //- Spheroid aspect ratio a/b of a cylinder of aspect ratio rc;
    //  throws std::domain_error below minCylinderAspectRatio
    static double spheroidAspectRatio(double rc);
};


} // End namespace fiberCore

#endif

// ************************************************************************* //
