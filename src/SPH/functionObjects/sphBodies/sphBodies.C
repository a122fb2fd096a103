// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "sphBodies.H"
#include "addToRunTimeSelectionTable.H"
#include "unitConversion.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphBodies, 0);
    addToRunTimeSelectionTable(functionObject, sphBodies, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::sphBodies::sphBodies
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphFunctionObject(name, runTime, dict)
{
    if (sph().bodies().empty())
    {
        FatalIOErrorInFunction(dict)
            << "Function object " << name << " (sphBodies): the case has no"
            << " moving walls (movingWalls in constant/sphProperties)"
            << exit(FatalIOError);
    }
    read(dict);
    writeStart();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::sphBodies::read(const dictionary& dict)
{
    sphFunctionObject::read(dict);

    if (writeToFile())
    {
        const auto bodies(sph().bodies());
        files_.clear();
        files_.setSize(bodies.size());
        forAll(files_, k)
        {
            files_.set(k, createFile(bodies[k].name));
            OFstream& os = files_[k];
            writeHeader(os, "Moving wall " + bodies[k].name + " (" + bodies[k].motion + ")");
            writeCommented(os, "Time");
            for
            (
                const char* c
              : {"(centre)", "angleZ_deg", "(velocity)", "(omega)",
                 "(force)", "(moment)", "(R)"}
            )
            {
                writeTabbed(os, c);
            }
            os  << endl;
        }
    }
    return true;
}


bool Foam::functionObjects::sphBodies::write()
{
    const auto bodies(sph().bodies());
    forAll(bodies, k)
    {
        const auto& b = bodies[k];
        const scalar angle = radToDeg(std::atan2(b.R.yx(), b.R.xx()));
        if (writeToFile() && k < files_.size())
        {
            OFstream& os = files_[k];
            writeCurrentTime(os);
            os  << tab << b.centre << tab << angle << tab << b.velocity
                << tab << b.omega << tab << b.force << tab << b.moment
                << tab << b.R << endl;
        }
        if (log)
        {
            Info<< type() << ' ' << name() << " at " << time_.timeName()
                << ": " << b.name << " centre " << b.centre << ", velocity "
                << b.velocity << ", force " << b.force << ", moment "
                << b.moment << endl;
        }
    }
    return true;
}


// ************************************************************************* //
