// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "cloudIO.H"
#include "OFstream.H"
#include <cerrno>

// * * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

template<class Type>
bool Foam::SPH::cloudIO::readField
(
    const Time& runTime,
    const word& instance,
    const word& cloudName,
    const word& name,
    Field<Type>& field,
    const label expectedSize,
    const bool required
)
{
    if (!found(runTime, instance, cloudName, name))
    {
        if (required)
        {
            FatalErrorInFunction
                << "Missing particle field "
                << runTime.path()/instance/cloudDir(cloudName)/name
                << exit(FatalError);
        }
        return false;
    }

    IOField<Type> f
    (
        IOobject
        (
            name,
            instance,
            cloudDir(cloudName),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    if (f.size() != expectedSize)
    {
        FatalErrorInFunction
            << "Field " << f.objectPath() << " has " << f.size()
            << " values but there are " << expectedSize << " particles"
            << exit(FatalError);
    }
    field.transfer(f);
    return true;
}


template<class Type>
void Foam::SPH::cloudIO::writeField
(
    const Time& runTime,
    const fileName& instance,
    const word& timeName,
    const word& cloudName,
    const word& name,
    const Field<Type>& field
)
{
    // The header names the final time directory; the file goes to
    // 'instance' (regIOobject::write would redirect it to the current time)
    IOField<Type> f
    (
        IOobject
        (
            name,
            timeName,
            cloudDir(cloudName),
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        field
    );

    const fileName file(runTime.path()/instance/cloudDir(cloudName)/name);
    {
        OFstream os
        (
            file,
            IOstream::streamFormat(runTime.writeFormat()),
            IOstream::currentVersion,
            IOstream::UNCOMPRESSED
        );
        errno = 0;
        bool ok = f.writeHeader(os) && f.writeData(os);
        IOobject::writeEndDivider(os);
        os.flush();
        ok = ok && os.good();
        if (!ok)
        {
            writeFailed(file, runTime.path()/instance);
        }
    }
}
