/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::fiberParticle

Description
    A rigid fiber: OpenFOAM particle (its centre, tracked through the mesh,
    across cyclic and processor faces) carrying the unit axis, length,
    diameter, velocity and angular velocity, and a global index.

    The velocities are solved by the cloud (fiberCloud) before the move;
    move() then tracks the centre along dt*U.

SourceFiles
    fiberParticleI.H
    fiberParticle.C
    fiberParticleIO.C

\*---------------------------------------------------------------------------*/

#ifndef fiberParticle_H
#define fiberParticle_H

#include "particle.H"
#include "IOstream.H"
#include "autoPtr.H"
#include "contiguous.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

// Forward Declarations
class fiberParticle;
class fiberCloud;
Ostream& operator<<(Ostream&, const fiberParticle&);

/*---------------------------------------------------------------------------*\
                        Class fiberParticle Declaration
\*---------------------------------------------------------------------------*/

class fiberParticle
:
    public particle
{
    // Private Data

        //- Unit axis
        vector axis_;

        //- Velocity of the centre
        vector U_;

        //- Angular velocity
        vector omega_;

        //- Length
        scalar length_;

        //- Diameter
        scalar diameter_;

        //- Global fiber index (input order), kept through transfers
        label id_;

        //- Whether it solves at this sub-step (with the fibers that need
        //  the sub-steps; not written, carried through transfers)
        bool subStepping_;

        //- When in this fluid step it solves next [s from the step's start]
        //  (a fiber that takes sub-steps at its own limit's multiple of the
        //  sub-step; not written, carried through transfers)
        scalar nextSolve_;

        //- Its place among the cloud's records of this sub-step
        //  (fiberCloud::recordFibers; not written to the case, carried
        //  through transfers but set again at each sub-step)
        label place_;


public:

    friend class Cloud<fiberParticle>;

    //- Tracking data: nothing beyond particle's
    typedef particle::trackingData trackingData;


    // Static Data Members

        //- Size in bytes of the fields
        static const std::size_t sizeofFields;


    // Constructors

        //- Construct from a position and a cell, with properties
        inline fiberParticle
        (
            const polyMesh& mesh,
            const vector& position,
            const label celli,
            const vector& axis,
            const scalar length,
            const scalar diameter,
            const label id
        );

        //- Construct from Istream
        fiberParticle
        (
            const polyMesh& mesh,
            Istream& is,
            bool readFields = true,
            bool newFormat = true
        );

        //- Construct and return a clone
        virtual autoPtr<particle> clone() const
        {
            return autoPtr<particle>(new fiberParticle(*this));
        }

        //- Factory class to read-construct particles (parallel transfer)
        class iNew
        {
            const polyMesh& mesh_;

        public:

            iNew(const polyMesh& mesh)
            :
                mesh_(mesh)
            {}

            autoPtr<fiberParticle> operator()(Istream& is) const
            {
                return autoPtr<fiberParticle>::New(mesh_, is, true);
            }
        };


    // Member Functions

        // Access

            inline const vector& axis() const;
            inline vector& axis();
            inline const vector& U() const;
            inline vector& U();
            inline const vector& omega() const;
            inline vector& omega();
            inline scalar length() const;
            inline scalar diameter() const;
            inline label id() const;
            inline bool subStepping() const;
            inline bool& subStepping();
            inline scalar nextSolve() const;
            inline scalar& nextSolve();
            inline label place() const;
            inline label& place();


        // Tracking

            //- Track the centre along dt*U
            bool move(fiberCloud&, trackingData&, const scalar dt);


        // Patch interactions

            //- Processor patch: hand over
            void hitProcessorPatch(fiberCloud&, trackingData&);

            //- Wall: the cloud keeps fiber ends off the walls, so the centre
            //  only reaches one by round-off; it is reflected
            void hitWallPatch(fiberCloud&, trackingData&);

            //- Rotate vectors by a cyclic transformation
            virtual void transformProperties(const tensor& T);

            //- Translation by a cyclic: nothing to change
            virtual void transformProperties(const vector& separation);


    // I-O

        static void readFields(Cloud<fiberParticle>& c);

        static void writeFields(const Cloud<fiberParticle>& c);


    // Ostream Operator

        friend Ostream& operator<<(Ostream&, const fiberParticle&);
};


// * * * * * * * * * * * * * * * * * Traits  * * * * * * * * * * * * * * * * //

template<> struct is_contiguous<fiberParticle> : std::true_type {};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "fiberParticleI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
