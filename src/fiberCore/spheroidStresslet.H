/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    fiberCore::spheroidStresslet

Description
    Hydrodynamic stresslet of a fiber's equivalent prolate spheroid
    (semi-axis a, unit axis p) in a locally linear flow of viscosity eta
    (Kim & Karrila, ch. 3):

        S = (20/3) pi eta a^3 [X_M d0 + Y_M d1 + Z_M d2] : E
          + 4 pi eta a^3 Y_H [(Delta x p) p + p (Delta x p)]

    E is the fluid's strain rate at the centre (only its symmetric,
    traceless part counts), Delta = Omega - omega the fluid's minus the
    fiber's angular velocity, and with q = E.p:

        d0:E = 3/2 (p.q) (pp - I/3)
        d1:E = pq + qp - 2 (p.q) pp
        d2:E = E + (p.q) (I + pp)/2 - pq - qp

    Y_H is the strain torque's (spheroidDrag), with its sign: the rotation
    part of S and the strain torque are adjoint, S(Delta):E = T(E).Delta.
    S is symmetric and traceless. A torque-free fiber has Y_M replaced by
    Y_M - (3/5) Y_H^2/Y_C; a fiber held by a torque does not.

    The other parts of a fiber's contribution to the particle stress, in
    the convention Sigma_ij = force component i on a plane of normal j:

        coupleStress(T)       = 1/2 eps.T,  (1/2 eps.T)_ij = 1/2 eps_ijk T_k
        pairVirial(r_ij, F_ij) = -F_ij r_ij^T, i.e. (.)_kl = -F_k r_l

    for a torque T on the fiber that is not hydrodynamic, and a force F_ij on
    body i from body j, r_ij = x_i - x_j. With the centres' separation the
    torques of the pair forces about the centres belong to T (Batchelor's
    particle stress, the first moment of the fluid's traction on each
    fiber). For central forces -F r^T = -r F^T.

SourceFiles
    spheroidStresslet.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_spheroidStresslet_H
#define fiberCore_spheroidStresslet_H

#include "fiberShape.H"

namespace fiberCore
{

class spheroidStresslet
{
    // Private data

        //- (20/3) pi eta a^3 X_M, Y_M, Z_M
        double axial_, shear_, transverse_;

        //- 4 pi eta a^3 Y_H
        double rotation_;


public:

    // Constructors

        //- Spheroid of semi-axis a with resistance functions r
        spheroidStresslet
        (
            double a,
            const spheroidResistance& r,
            double eta
        );

        //- A fiber's equivalent spheroid
        spheroidStresslet(const fiberShape& shape, double eta);


    // Member functions

        //- Stresslet of the strain rate, the fiber turning with the fluid
        tensor3 strainPart(const vector3& p, const tensor3& E) const;

        //- Stresslet of the fiber's rotation relative to the fluid
        tensor3 rotationPart(const vector3& p, const vector3& Delta) const;

        //- Stresslet: strainPart + rotationPart
        tensor3 stresslet
        (
            const vector3& p,
            const tensor3& E,
            const vector3& Delta
        ) const;
};


//- Antisymmetric stress 1/2 eps.T of a torque T,
//  (1/2 eps.T)_ij = 1/2 eps_ijk T_k (inline: summed over every contact)
inline tensor3 coupleStress(const vector3& T)
{
    tensor3 C;
    C <<         0,  0.5*T(2), -0.5*T(1),
         -0.5*T(2),         0,  0.5*T(0),
          0.5*T(1), -0.5*T(0),         0;
    return C;
}

//- Interaction virial -F_ij r_ij^T of the force F_ij on i from j,
//  r_ij = x_i - x_j (inline: it is summed over every pair)
inline tensor3 pairVirial(const vector3& rij, const vector3& Fij)
{
    return -Fij*rij.transpose();
}


} // End namespace fiberCore

#endif

// ************************************************************************* //
