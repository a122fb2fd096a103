/*---------------------------------------------------------------------------*\
Application
    sphToVTK

Group
    grpPostProcessingUtilities

Description
    Converts the particle clouds of an sphFoam case to VTK XML PolyData, in
    the layout that foamToVTK gives a lagrangian cloud, without a mesh:

        <case>/VTK/lagrangian/<cloud>/<cloud>_<timeIndex>.vtp
        <case>/VTK/lagrangian/<cloud>/<cloud>.vtp.series

    For each selected time the cloud <time>/lagrangian/<cloud>/ is read
    (legacy positions and every labelField, scalarField and vectorField
    IOField there) and written with Foam::SPH::vtkCloudWriter: positions
    as points with one vertex cell each, every field as point data under
    its own name.  The time index in the file name is the 'index' of
    <time>/uniform/time (as foamToVTK takes it; without that file, the
    position of the time in the selection, as foamToVTK).  The .series is
    updated as foamToVTK updates it: entries before the first converted
    time are kept, later ones replaced.  sphFoam writes the same files at
    run time with 'writeVTK yes;' in system/controlDict.

Usage
    \b sphToVTK [OPTIONS]

    Options:
      - \par -case \<dir\>
        Case directory

      - \par -time \<ranges\>, -latestTime, -noZero, -constant
        Time selection, as foamToVTK (timeSelector); default: all times

      - \par -fields \<wordRes\>
        Convert only these fields, e.g. -fields '(U p)' (the positions are
        always written; foamToVTK v1912 ignores -fields for clouds)

      - \par -ascii
        Write ascii instead of zlib-compressed binary

      - \par -name \<subdir\>
        Output directory instead of VTK

      - \par -overwrite
        Remove the output cloud directory first

      - \par -cloud \<name\>
        Cloud name (default: cloudName of constant/sphProperties, else
        particles)

      - \par -decomposed
        Read the processor directories (sphDecompose's, or a decomposed
        run's): the times of processor0, each written as one cloud of
        every processor's particles in the order of their ids, the files
        the same as for the reconstructed case

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "timeSelector.H"
#include "IOdictionary.H"
#include "OSspecific.H"
#include "cloudIO.H"
#include "vtkCloudWriter.H"
#include "cloudFields.H"

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The note and the options of the utility
void addOptions()
{
    argList::addNote
    (
        "Convert the particle clouds of an sphFoam case to VTK (.vtp and"
        " .vtp.series, foamToVTK's lagrangian layout); needs no mesh"
    );
    argList::noParallel();
    timeSelector::addOptions();

    argList::addBoolOption
    (
        "ascii",
        "Write in ASCII format instead of (zlib-compressed) binary"
    );
    argList::addOption
    (
        "fields",
        "wordRes",
        "Specify single or multiple fields to write (all by default)\n"
        "Eg, 'U' or '(U p \"d.*\")'"
    );
    argList::addOption
    (
        "name",
        "subdir",
        "Directory name for VTK output (default: 'VTK')"
    );
    argList::addBoolOption
    (
        "overwrite",
        "Remove any existing output of the cloud first"
    );
    argList::addOption
    (
        "cloud",
        "name",
        "Cloud name (default: cloudName of constant/sphProperties,"
        " else 'particles')"
    );
    argList::addBoolOption
    (
        "decomposed",
        "Read the processor directories: one cloud of all their particles"
    );
}


//- Cloud name: option, constant/sphProperties, 'particles'
word cloudNameOf(const argList& args, const Time& runTime)
{
    word cloudName("particles");
    if (!args.readIfPresent("cloud", cloudName))
    {
        IOdictionary sphProperties
        (
            IOobject
            (
                "sphProperties",
                runTime.constant(),
                runTime,
                IOobject::READ_IF_PRESENT,
                IOobject::NO_WRITE,
                false
            )
        );
        sphProperties.readIfPresent("cloudName", cloudName);
    }

    return cloudName;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    addOptions();

    #include "setRootCase.H"
    #include "createTime.H"

    const bool ascii = args.found("ascii");

    wordRes selectedFields;
    args.readListIfPresent<wordRe>("fields", selectedFields);

    const word cloudName(cloudNameOf(args, runTime));

    const word vtkDirName = args.getOrDefault<word>("name", "VTK");
    const fileName outputDir(args.globalPath()/vtkDirName);

    SPH::vtkCloudWriter writer(outputDir, cloudName, ascii);

    if (args.found("overwrite") && isDir(writer.dir()))
    {
        Info<< "Removing old directory "
            << writer.dir().relative(args.globalPath()) << nl << endl;
        rmDir(writer.dir());
    }

    // A decomposed case: the times of processor0
    PtrList<Time> procTimes;
    const bool decomposed = args.found("decomposed");
    if (decomposed) SPH::cloudFields::processorTimes(args, procTimes);
    instantList timeDirs
    (
        decomposed
      ? timeSelector::select(procTimes[0].times(), args)
      : timeSelector::select0(runTime, args)
    );

    label nWritten = 0;

    forAll(timeDirs, timei)
    {
        if (decomposed)
        {
            procTimes[0].setTime(timeDirs[timei], timei);
            const word tn(procTimes[0].timeName());
            Info<< "Time: " << tn << endl;
            const SPH::cloudFields all
            (
                SPH::cloudFields::gather(procTimes, tn, cloudName)
            );
            const label nFields = writer.setCloud(all, selectedFields);
            const fileName file
            (
                writer.write(procTimes[0].value(), procTimes[0].timeIndex())
            );
            ++nWritten;
            Info<< "    Lagrangian: " << file.relative(args.globalPath())
                << " (" << writer.size() << " particles from "
                << procTimes.size() << " processor directories, " << nFields
                << " fields)" << endl;
            continue;
        }

        // Reads <time>/uniform/time: the index of the written time
        runTime.setTime(timeDirs[timei], timei);

        Info<< "Time: " << runTime.timeName() << endl;

        const fileName positions
        (
            runTime.path()/runTime.timeName()
           /SPH::cloudIO::cloudDir(cloudName)/"positions"
        );
        if (!isFile(positions))
        {
            Info<< "    no cloud " << cloudName << endl;
            continue;
        }

        const label nFields =
            writer.readCloud(runTime, runTime.timeName(), selectedFields);

        const fileName file
        (
            writer.write(runTime.value(), runTime.timeIndex())
        );
        ++nWritten;

        Info<< "    Lagrangian: " << file.relative(args.globalPath())
            << " (" << writer.size() << " particles, " << nFields
            << " fields)" << endl;
    }

    if (!nWritten)
    {
        WarningInFunction
            << "No time directory with a cloud " << cloudName
            << " was converted" << endl;
    }

    Info<< "\nEnd\n" << endl;

    return 0;
}


// ************************************************************************* //
