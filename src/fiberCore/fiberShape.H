/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::fiberShape

Description
    A rigid cylindrical fiber of length l, diameter D and density rho_p: its
    mass and inertia (the cylinder's),

        m = rho_p pi D^2 l/4,  I_par = m D^2/8,  I_perp = m (l^2/12 + D^2/16),

    and its hydrodynamically equivalent prolate spheroid (Cox): semi-axes
    a = l/2 and b = a/re, re = 1.24 (l/D)/sqrt(ln(l/D)).

SourceFiles
    fiberShape.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_fiberShape_H
#define fiberCore_fiberShape_H

#include "spheroidResistance.H"

#include <Eigen/Dense>

namespace fiberCore
{

using vector3 = Eigen::Vector3d;
using tensor3 = Eigen::Matrix3d;

class fiberShape
{
    // Private data

        double length_;
        double diameter_;
        double density_;
        double spheroidAspectRatio_;
        spheroidResistance resistance_;


public:

    // Constructors

        //- From length, diameter and density; throws std::domain_error for
        //  non-positive sizes or l/D outside Cox's range
        fiberShape(double length, double diameter, double density);


    // Member functions

        double length() const { return length_; }
        double diameter() const { return diameter_; }
        double density() const { return density_; }
        double aspectRatio() const { return length_/diameter_; }

        double volume() const;
        double mass() const;

        //- Moments of inertia about and across the axis
        double inertiaParallel() const;
        double inertiaPerpendicular() const;

        //- Inertia tensor for axis z: I_perp (I - zz) + I_par zz
        tensor3 inertia(const vector3& z) const;

        //- Equivalent spheroid: semi-major axis a, aspect ratio a/b
        double a() const { return 0.5*length_; }
        double spheroidAspectRatio() const { return spheroidAspectRatio_; }

        const spheroidResistance& resistance() const { return resistance_; }
};


} // End namespace fiberCore

#endif

// ************************************************************************* //
