// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
// VTK first: its headers must not see OpenFOAM's macros
#include <vtkSmartPointer.h>
#include <vtkPolyData.h>
#include <vtkPoints.h>
#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkPointData.h>
#include <vtkFieldData.h>
#include <vtkXMLPolyDataWriter.h>

#include "vtkCloudWriter.H"
#include "cloudIO.H"
#include "PstreamReduceOps.H"
#include "IOobjectList.H"
#include "labelIOField.H"
#include "scalarIOField.H"
#include "vectorIOField.H"
#include "OFstream.H"
#include "IFstream.H"
#include "OSspecific.H"

#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <regex>
#include <sstream>
#include <type_traits>
#include <unistd.h>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Flush a written file to disk (before it is renamed into place)
void syncFile(const Foam::fileName& file)
{
    const int fd = ::open(file.c_str(), O_RDONLY);
    if (fd >= 0)
    {
        ::fsync(fd);
        ::close(fd);
    }
}


//- Rename a completed temporary file into place
void commitFile(const Foam::fileName& tmp, const Foam::fileName& file)
{
    syncFile(tmp);
    if (std::rename(tmp.c_str(), file.c_str()) != 0)
    {
        FatalErrorInFunction
            << "Cannot rename " << tmp << " to " << file
            << Foam::exit(Foam::FatalError);
    }
}


//- Hidden temporary name in the directory of file
Foam::fileName writingName(const Foam::fileName& file)
{
    return file.path()/("." + file.name() + ".writing");
}


//- foamToVTK's test for keeping an entry of an existing series
bool lessThan(const Foam::scalar val, const Foam::scalar upper)
{
    return val < upper && Foam::mag(val - upper) > Foam::ROOTVSMALL;
}


//- One-component VTK array of a field
template<class ArrayType, class FieldType>
vtkSmartPointer<vtkDataArray> componentArray
(
    const Foam::word& name,
    const FieldType& f
)
{
    auto a = vtkSmartPointer<ArrayType>::New();
    a->SetName(name.c_str());
    a->SetNumberOfComponents(1);
    a->SetNumberOfTuples(f.size());
    for (Foam::label i = 0; i < f.size(); ++i)
    {
        a->SetValue(i, f[i]);
    }
    return a;
}


//- vtkDataArray of a label field (Int32, or Int64 with 64-bit labels)
vtkSmartPointer<vtkDataArray> labelArray
(
    const Foam::word& name,
    const Foam::labelField& f
)
{
    typedef typename std::conditional
    <
        sizeof(Foam::label) == 4, vtkIntArray, vtkTypeInt64Array
    >::type arrayType;
    return componentArray<arrayType>(name, f);
}


vtkSmartPointer<vtkDataArray> scalarArray
(
    const Foam::word& name,
    const Foam::scalarField& f
)
{
    return componentArray<vtkDoubleArray>(name, f);
}


vtkSmartPointer<vtkDoubleArray> vectorArray
(
    const Foam::word& name,
    const Foam::vectorField& f
)
{
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name.c_str());
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(f.size());
    for (Foam::label i = 0; i < f.size(); ++i)
    {
        for (int d = 0; d < 3; ++d)
        {
            a->SetValue(3*i + d, f[i][d]);
        }
    }
    return a;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::vtkCloudWriter::vtkCloudWriter
(
    const fileName& outputDir,
    const word& cloudName,
    const bool ascii
)
:
    dir_(outputDir/"lagrangian"/cloudName),
    cloudName_(cloudName),
    ascii_(ascii),
    seriesLoaded_(false)
{}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::word Foam::SPH::vtkCloudWriter::vtpName
(
    const word& cloudName,
    const label timeIndex
)
{
    return cloudName + "_" + Foam::name(timeIndex) + ".vtp";
}


Foam::word Foam::SPH::vtkCloudWriter::seriesName(const word& cloudName)
{
    return cloudName + ".vtp.series";
}


Foam::scalar Foam::SPH::vtkCloudWriter::timeValue(const word& timeName)
{
    scalar t = 0;
    if (!readScalar(timeName, t))
    {
        FatalErrorInFunction
            << "Time name " << timeName << " is not a number"
            << exit(FatalError);
    }
    return t;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::SPH::vtkCloudWriter::checkSize
(
    const word& name,
    const label size
) const
{
    if (size != positions_.size())
    {
        FatalErrorInFunction
            << "Field " << name << " of cloud " << cloudName_ << " has "
            << size << " values but there are " << positions_.size()
            << " particles" << exit(FatalError);
    }
}


void Foam::SPH::vtkCloudWriter::loadSeries(const scalar t)
{
    series_.clear();
    seriesLoaded_ = true;

    const fileName file(dir_/seriesName(cloudName_));
    if (!isFile(file))
    {
        return;
    }

    std::ifstream is(file.c_str());
    std::stringstream buf;
    buf << is.rdbuf();
    const std::string text(buf.str());

    // { "name" : "<file>", "time" : <value> }
    static const std::regex entry
    (
        "\\{\\s*\"name\"\\s*:\\s*\"([^\"]*)\"\\s*,"
        "\\s*\"time\"\\s*:\\s*([^\\s,}]+)\\s*\\}"
    );
    for
    (
        std::sregex_iterator it(text.begin(), text.end(), entry), end;
        it != end;
        ++it
    )
    {
        const word name((*it)[1].str());
        scalar value = 0;
        if
        (
            readScalar((*it)[2].str(), value)
         && lessThan(value, t)
         && isFile(dir_/name)
        )
        {
            series_.append(Tuple2<scalar, word>(value, name));
        }
    }
}


void Foam::SPH::vtkCloudWriter::writeSeries() const
{
    const fileName file(dir_/seriesName(cloudName_));
    const fileName tmp(writingName(file));
    {
        // Precision: IOstream::defaultPrecision(), as foamToVTK
        OFstream os(tmp);
        os  << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
        forAll(series_, i)
        {
            os  << "    { \"name\" : \"" << series_[i].second()
                << "\", \"time\" : " << series_[i].first() << " }";
            if (i + 1 < series_.size())
            {
                os  << ',';
            }
            os  << nl;
        }
        os  << "  ]\n}\n";
        if (!os.good())
        {
            FatalErrorInFunction
                << "Failed writing " << tmp << exit(FatalError);
        }
    }
    commitFile(tmp, file);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::SPH::vtkCloudWriter::clear()
{
    positions_.clear();
    labelFields_.clear();
    scalarFields_.clear();
    vectorFields_.clear();
}


void Foam::SPH::vtkCloudWriter::setPositions(const vectorField& positions)
{
    clear();
    positions_ = positions;
}


void Foam::SPH::vtkCloudWriter::addField
(
    const word& name,
    const labelField& field
)
{
    checkSize(name, field.size());
    labelFields_.set(name, field);
}


void Foam::SPH::vtkCloudWriter::addField
(
    const word& name,
    const scalarField& field
)
{
    checkSize(name, field.size());
    scalarFields_.set(name, field);
}


void Foam::SPH::vtkCloudWriter::addField
(
    const word& name,
    const vectorField& field
)
{
    checkSize(name, field.size());
    vectorFields_.set(name, field);
}


Foam::label Foam::SPH::vtkCloudWriter::setCloud
(
    const cloudFields& cloud,
    const wordRes& select
)
{
    clear();
    setPositions(cloud.positions());
    label nFields = 0;
    auto add = [&](const auto& table)
    {
        for (const word& name : table.sortedToc())
        {
            if (select.empty() || select.match(name))
            {
                addField(name, table[name]);
                ++nFields;
            }
        }
    };
    add(cloud.labelFields());
    add(cloud.scalarFields());
    add(cloud.vectorFields());
    return nFields;
}


Foam::label Foam::SPH::vtkCloudWriter::readCloud
(
    const Time& runTime,
    const word& timeName,
    const wordRes& select
)
{
    const fileName local(cloudIO::cloudDir(cloudName_));

    setPositions
    (
        cloudIO::readPositions(runTime.path()/timeName/local/"positions")
    );
    const label n = positions_.size();

    // The field files present, by class (IOField<label|scalar|vector>)
    IOobjectList objects(runTime, timeName, local);
    objects.erase("positions");
    objects.erase("coordinates");

    label nFields = 0;
    auto selected = [&](const word& name)
    {
        return select.empty() || select.match(name);
    };

    for (const word& name : objects.sortedNames(labelIOField::typeName))
    {
        if (!selected(name)) continue;
        labelField f;
        cloudIO::readField(runTime, timeName, cloudName_, name, f, n, true);
        labelFields_.set(name, std::move(f));
        ++nFields;
    }
    for (const word& name : objects.sortedNames(scalarIOField::typeName))
    {
        if (!selected(name)) continue;
        scalarField f;
        cloudIO::readField(runTime, timeName, cloudName_, name, f, n, true);
        scalarFields_.set(name, std::move(f));
        ++nFields;
    }
    for (const word& name : objects.sortedNames(vectorIOField::typeName))
    {
        if (!selected(name)) continue;
        vectorField f;
        cloudIO::readField(runTime, timeName, cloudName_, name, f, n, true);
        vectorFields_.set(name, std::move(f));
        ++nFields;
    }
    return nFields;
}


Foam::fileName Foam::SPH::vtkCloudWriter::write
(
    const scalar t,
    const label timeIndex
)
{
    const label n = positions_.size();

    auto pd = vtkSmartPointer<vtkPolyData>::New();

    // Points (Float64)
    {
        auto pts = vtkSmartPointer<vtkPoints>::New();
        pts->SetData(vectorArray("Points", positions_));
        pd->SetPoints(pts);
    }

    // One vertex cell per particle
    {
        auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
        auto conn = vtkSmartPointer<vtkIdTypeArray>::New();
        offsets->SetNumberOfValues(n + 1);
        conn->SetNumberOfValues(n);
        for (label i = 0; i < n; ++i)
        {
            offsets->SetValue(i, i);
            conn->SetValue(i, i);
        }
        offsets->SetValue(n, n);
        auto verts = vtkSmartPointer<vtkCellArray>::New();
        verts->SetData(offsets, conn);
        pd->SetVerts(verts);
    }

    // Field data, as foamToVTK
    {
        auto tv = vtkSmartPointer<vtkDoubleArray>::New();
        tv->SetName("TimeValue");
        tv->SetNumberOfComponents(1);
        tv->SetNumberOfTuples(1);
        tv->SetValue(0, t);
        pd->GetFieldData()->AddArray(tv);
    }

    // Point data in foamToVTK's order: labels, scalars, vectors, by name
    vtkPointData* ptd = pd->GetPointData();
    for (const word& name : labelFields_.sortedToc())
    {
        ptd->AddArray(labelArray(name, labelFields_[name]));
    }
    for (const word& name : scalarFields_.sortedToc())
    {
        ptd->AddArray(scalarArray(name, scalarFields_[name]));
    }
    for (const word& name : vectorFields_.sortedToc())
    {
        ptd->AddArray(vectorArray(name, vectorFields_[name]));
    }

    mkDir(dir_);
    const word name(vtpName(cloudName_, timeIndex));
    const fileName file(dir_/name);
    const fileName tmp(writingName(file));
    {
        auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
        writer->SetFileName(tmp.c_str());
        writer->SetInputData(pd);
        writer->SetHeaderTypeToUInt64();
        if (ascii_)
        {
            writer->SetDataModeToAscii();
            writer->SetCompressorTypeToNone();
        }
        else
        {
            // Inline base64 (as foamToVTK writes), zlib-compressed: appended
            // raw data is not read by ParaView 5.11 with Debian 12's current
            // libexpat1 (2.5.0-1+deb12u5: "not well-formed (invalid token)"
            // at the raw block), while the data in XML text always is
            writer->SetDataModeToBinary();
            writer->SetCompressorTypeToZLib();
        }
        if (writer->Write() != 1 || writer->GetErrorCode() != 0)
        {
            rm(tmp);
            FatalErrorInFunction
                << "VTK failed writing " << tmp << exit(FatalError);
        }
    }
    commitFile(tmp, file);

    // Series: as foamToVTK, read once, then replace or append
    if (!seriesLoaded_)
    {
        loadSeries(t);
    }
    bool replaced = false;
    for (Tuple2<scalar, word>& e : series_)
    {
        if (e.second() == name)
        {
            e.first() = t;
            replaced = true;
            break;
        }
    }
    if (!replaced)
    {
        series_.append(Tuple2<scalar, word>(t, name));
    }
    writeSeries();

    return file;
}


void Foam::SPH::vtkCloudWriter::writeTime
(
    const Time& runTime,
    const word& cloudName,
    const bool ascii
)
{
    if (Pstream::parRun())
    {
        // Every rank's time directory committed before the master reads
        returnReduce(label(1), sumOp<label>());
        if (Pstream::master())
        {
            // The processor directories read by the master alone
            const bool parRun = UPstream::parRun();
            UPstream::parRun() = false;
            PtrList<Time> procTimes(Pstream::nProcs());
            forAll(procTimes, k)
            {
                procTimes.set
                (
                    k,
                    new Time
                    (
                        Time::controlDictName, runTime.rootPath(),
                        runTime.globalCaseName()/("processor" + Foam::name(k))
                    )
                );
            }
            vtkCloudWriter vtk(runTime.globalPath()/"VTK", cloudName, ascii);
            vtk.setCloud
            (
                cloudFields::gather(procTimes, runTime.timeName(), cloudName)
            );
            const fileName file
            (
                vtk.write(timeValue(runTime.timeName()), runTime.timeIndex())
            );
            UPstream::parRun() = parRun;
            Info<< "Wrote " << file.relative(runTime.globalPath()) << endl;
        }
        returnReduce(label(1), sumOp<label>());
        return;
    }
    vtkCloudWriter vtk(runTime.path()/"VTK", cloudName, ascii);
    vtk.readCloud(runTime, runTime.timeName());
    const fileName file
    (
        vtk.write(timeValue(runTime.timeName()), runTime.timeIndex())
    );
    Info<< "Wrote " << file.relative(runTime.path()) << endl;
}


// ************************************************************************* //
