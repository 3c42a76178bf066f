/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::fiberRodWriter

Description
    Writes a cloud's fibers as closed cylinders of their real length and
    diameter (8-sided, capped) to a legacy VTK polydata file per write time,
    VTK/<cloud>/<cloud>_<time>.vtk, with per-rod fiberId, U, omega and axis,
    and keeps the series file VTK/<cloud>/<cloud>.vtk.series that ParaView
    opens as one time-dependent dataset. Gathered to and written by the
    master processor.

SourceFiles
    fiberRodWriter.C

\*---------------------------------------------------------------------------*/

#ifndef fiberRodWriter_H
#define fiberRodWriter_H

#include "fiberCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class fiberRodWriter Declaration
\*---------------------------------------------------------------------------*/

class fiberRodWriter
{
    // Private Data

        const fiberCloud& cloud_;


    // Private Member Functions

        //- Rewrite the series file from the rod files present
        void writeSeries(const fileName& dir) const;


public:

    //- Sides of each rod's polygonal cross-section
    static const label nSides = 8;


    // Constructors

        explicit fiberRodWriter(const fiberCloud& cloud);


    // Member Functions

        //- Write the rods at the current time
        void write() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
