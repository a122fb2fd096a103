// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "sphProbes.H"
#include "addToRunTimeSelectionTable.H"
#include "IOmanip.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphProbes, 0);
    addToRunTimeSelectionTable(functionObject, sphProbes, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::sphProbes::createFiles()
{
    files_.clear();
    if (!writeToFile()) return;

    // As OpenFOAM's probes: no extension, overwritten on a rerun
    const fileName dir
    (
        baseFileDir()/prefix_/time_.timeName(time_.startTime().value())
    );
    mkDir(dir);

    const label w = writePrecision_ + 7;
    files_.setSize(fields_.size());
    forAll(fields_, k)
    {
        files_.set(k, new OFstream(dir/fields_[k]));
        OFstream& os = files_[k];
        os.precision(writePrecision_);
        forAll(points_, pi)
        {
            os  << "# Probe " << pi << ' ' << points_[pi] << nl;
        }
        os  << '#' << setw(w - 1) << "Probe";
        forAll(points_, pi) os << ' ' << setw(w) << pi;
        os  << nl << '#' << setw(w - 1) << "Time" << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::sphProbes::sphProbes
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphFunctionObject(name, runTime, dict)
{
    read(dict);
    writeStart();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::sphProbes::read(const dictionary& dict)
{
    sphFunctionObject::read(dict);
    writePrecision_ = dict.getOrDefault<label>("writePrecision", 10);

    fields_ = dict.getOrDefault<wordList>("fields", wordList({"p"}));
    for (const word& f : fields_)
    {
        if (f != "p" && f != "rho" && f != "U")
        {
            FatalIOErrorInFunction(dict)
                << "Unknown probe field " << f << " (valid: p rho U)"
                << exit(FatalIOError);
        }
    }
    points_ = dict.get<List<point>>("points");
    if (points_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'points' is empty" << exit(FatalIOError);
    }

    createFiles();
    return true;
}


bool Foam::functionObjects::sphProbes::write()
{
    List<point> pts(points_.size());
    forAll(points_, i) pts[i] = planar(points_[i]);

    scalarField gamma, p, rho;
    vectorField U;
    sph().sampling().sampleFluid(pts, gamma, p, rho, U);

    const label w = writePrecision_ + 7;
    forAll(files_, k)
    {
        OFstream& os = files_[k];
        os  << setw(w) << time_.timeOutputValue();
        forAll(pts, pi)
        {
            os  << ' ';
            if (fields_[k] == "p") os << setw(w) << p[pi];
            else if (fields_[k] == "rho") os << setw(w) << rho[pi];
            else os << U[pi];
        }
        os  << endl;
    }

    return true;
}


// ************************************************************************* //
