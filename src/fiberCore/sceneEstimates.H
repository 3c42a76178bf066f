/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::sceneEstimates

Description
    Each term's share of the force or torque on a typical fiber of a
    suspension in shear gamma_dot, against the shear's own: the drag of the
    end's speed gamma_dot l/2 across the axis, F_s = 6 pi eta a Y_A
    gamma_dot l/2, and the torque that turns it, T_s = 8 pi eta a^3 Y_C
    gamma_dot/2 (a = l/2):

        inertia        the Stokes number gamma_dot max(tau_v, tau_omega)
        body force     |F_b|/F_s
        field torque   its largest value over T_s (= K/gamma_dot)
        magnetic pairs two poles M S (S = pi D^2/4) at the mean spacing
                       n^(-1/3), (mu0/4 pi)(M S)^2 n^(2/3)/F_s, and a
                       diameter apart (as in a chain), (mu0/4 pi)(M S)^2/
                       (D^2 F_s)
        contacts       n l^3, the fibers a fiber's orbit sweeps

    so that the solver can say at start-up which switched-on terms are
    negligible and which switched-off ones matter.

SourceFiles
    sceneEstimates.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_sceneEstimates_H
#define fiberCore_sceneEstimates_H

#include "fiberShape.H"

namespace fiberCore
{

struct sceneEstimates
{
    double inertia;
    double bodyForce;
    double fieldTorque;
    double magneticPairs;
    double touchingPoles;
    double contacts;

    //- The shares for fibers of this shape in a fluid of viscosity eta at
    //  shear rate gammaDot > 0: number density n, body force magnitude,
    //  largest field torque, magnetisation M
    sceneEstimates
    (
        const fiberShape& shape,
        double eta,
        double gammaDot,
        double n,
        double bodyForce,
        double largestFieldTorque,
        double M
    );
};


} // End namespace fiberCore

#endif

// ************************************************************************* //
