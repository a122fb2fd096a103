/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::vtkCloudWriter

Description
    Writes the particles of one time as VTK XML PolyData with the VTK
    library, in the layout that OpenFOAM's foamToVTK (v1912) gives a
    lagrangian cloud, so that ParaView opens either output the same way:

        <outputDir>/lagrangian/<cloud>/<cloud>_<timeIndex>.vtp
        <outputDir>/lagrangian/<cloud>/<cloud>.vtp.series

    The .vtp holds the positions as Points, one vertex cell per particle
    (Verts, so that ParaView draws the points in every representation),
    field data TimeValue, and every particle field as point data under its
    name in the time directory (U, p, rho, mass, type, origId, dUdt, ...),
    in foamToVTK's order: label fields, then scalar, then vector fields,
    each group sorted by name.  Components: 1 for scalar and label fields,
    3 for vectors and points.

    The .vtp.series is the JSON time series that ParaView opens:

        {
          "file-series-version" : "1.0",
          "files" : [
            { "name" : "particles_382.vtp", "time" : 0.02 }
          ]
        }

    maintained like foamToVTK does: on the first write of a writer object
    the existing series is read and only the entries earlier than the time
    being written whose .vtp exists are kept (a restart from an earlier
    time drops the later ones); each write then replaces or appends its
    entry.  Times are written with IOstream::defaultPrecision() (the
    controlDict writePrecision), as foamToVTK writes them.

    Differences from foamToVTK: values are written as Float64 (points and
    scalar/vector fields; foamToVTK writes Float32), labels as Int32 (Int64
    with 64-bit labels), TimeValue as Float64; the file has Verts (foamToVTK
    writes none); the binary format is inline base64, zlib-compressed
    (foamToVTK writes inline, uncompressed base64; appended raw data is not
    read by ParaView 5.11 with Debian 12's current libexpat1); no header
    comment.  Everything is written atomically: the .vtp and the
    .series are written under a hidden temporary name in the same directory
    (.<name>.writing), flushed to disk and renamed into place, so that a
    reader never sees a half-written file.

Usage
    \verbatim
    SPH::vtkCloudWriter writer(runTime.path()/"VTK", "particles");
    writer.readCloud(runTime, runTime.timeName());  // positions + IOFields
    writer.write(timeValue, runTime.timeIndex());
    \endverbatim

    or set the positions and fields directly (setPositions, addField) and
    write.

    \table
        Argument   | Description                               | Required | Default
        outputDir  | top output directory (foamToVTK's VTK)    | yes |
        cloudName  | name of the cloud (sub-directory, file stem) | yes |
        ascii      | ascii instead of compressed binary        | no  | false
    \endtable

    sphFoam writes it at every write time with 'writeVTK yes;' in
    system/controlDict (see Foam::SPH::sphSystem); the sphToVTK utility
    converts written time directories.

SourceFiles
    vtkCloudWriter.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_vtkCloudWriter_H
#define SPH_vtkCloudWriter_H

#include "Time.H"
#include "vectorField.H"
#include "labelField.H"
#include "wordRes.H"
#include "Tuple2.H"
#include "DynamicList.H"
#include "HashTable.H"
#include "cloudFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class vtkCloudWriter
{
    // Private Data

        //- Output directory of the cloud: <outputDir>/lagrangian/<cloud>
        fileName dir_;

        word cloudName_;

        bool ascii_;

        //- Positions and fields of the time being written
        vectorField positions_;
        HashTable<labelField> labelFields_;
        HashTable<scalarField> scalarFields_;
        HashTable<vectorField> vectorFields_;

        //- Series entries (time, file name) and whether the existing
        //  .series has been read
        DynamicList<Tuple2<scalar, word>> series_;
        bool seriesLoaded_;


    // Private Member Functions

        //- Check the size of a field against the positions
        void checkSize(const word& name, const label size) const;

        //- Read the existing series: keep entries before t whose file exists
        void loadSeries(const scalar t);

        //- Write the .series (atomic)
        void writeSeries() const;


public:

    // Constructors

        //- Construct for the cloud in outputDir/lagrangian/cloudName
        vtkCloudWriter
        (
            const fileName& outputDir,
            const word& cloudName,
            const bool ascii = false
        );


    // Static Functions

        //- Name of the .vtp of a time index: <cloud>_<timeIndex>.vtp
        static word vtpName(const word& cloudName, const label timeIndex);

        //- Name of the series file: <cloud>.vtp.series
        static word seriesName(const word& cloudName);

        //- The value of a time directory name, as OpenFOAM lists the times
        //  (foamToVTK's time value); FatalError if the name is no number
        static scalar timeValue(const word& timeName);


    // Member Functions

        //- Directory the files go to
        const fileName& dir() const { return dir_; }

        //- Number of particles set
        label size() const { return positions_.size(); }

        //- Clear the positions and fields (the series is kept)
        void clear();

        //- Set the positions; fields added afterwards must match in size
        void setPositions(const vectorField& positions);

        //- Add (or replace) a point field
        void addField(const word& name, const labelField& field);
        void addField(const word& name, const scalarField& field);
        void addField(const word& name, const vectorField& field);

        //- Read <timeName>/lagrangian/<cloud>/: the legacy positions and
        //  every labelField, scalarField and vectorField IOField there
        //  (only those matching 'select' when it is not empty). Returns the
        //  number of fields read.
        label readCloud
        (
            const Time& runTime,
            const word& timeName,
            const wordRes& select = wordRes()
        );

        //- Set the positions and the fields of a cloud (those matching
        //  'select' when it is not empty); returns the number of fields
        label setCloud(const cloudFields& cloud, const wordRes& select = wordRes());

        //- Write the .vtp of time index timeIndex with time value t and
        //  update the .series; returns the path of the .vtp
        fileName write(const scalar t, const label timeIndex);

    //- Write the cloud of the current time directory of runTime (as
    //  written) to <case>/VTK, foamToVTK's layout; logs the file.  In a
    //  parallel run (collective) the master writes the processor
    //  directories' clouds together, in id order, as sphToVTK -decomposed
    static void writeTime
    (
        const Time& runTime,
        const word& cloudName,
        const bool ascii
    );
};


} // End namespace SPH
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
