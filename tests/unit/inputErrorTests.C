/*---------------------------------------------------------------------------*\
Description
    Input errors stop with OpenFOAM's FatalIOError (thrown, see main), with a
    message a user can act on.  The dictionaries are read from a temporary
    file with IFstream, so that the error carries the file name and line:
      - an unknown kernel type names the bad name, the five valid kernels,
        the file and the line of the kernel dictionary's entries;
      - hdx -1 (and hdx 0) gives an error naming hdx;
      - hdx abc (wrong token type) gives an error naming the bad token and
        the line;
      - a dimension other than 2 or 3 is an error; no type means wendlandC2.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "sphTestHelpers.H"
#include "IFstream.H"
#include "OStringStream.H"
#include <fstream>
#include <cstdlib>
#include <unistd.h>

using namespace sphTest;

namespace
{

//- A temporary file with the given text, removed on destruction
class tempFile
{
    std::string path_;

public:

    explicit tempFile(const std::string& text)
    {
        const char* tmp = std::getenv("TMPDIR");
        std::string tmpl =
            std::string(tmp && *tmp ? tmp : "/tmp") + "/sphUnitTests_XXXXXX";
        std::vector<char> buf(tmpl.begin(), tmpl.end());
        buf.push_back('\0');
        const int fd = mkstemp(buf.data());
        if (fd < 0) throw std::runtime_error("mkstemp failed for " + tmpl);
        ::close(fd);
        path_ = buf.data();
        std::ofstream os(path_);
        os << text;
    }

    ~tempFile() { std::remove(path_.c_str()); }

    const std::string& path() const { return path_; }
};


//- The full text of an OpenFOAM error, as it would be printed
std::string fullText(const Foam::IOerror& e)
{
    Foam::OStringStream os;
    e.write(os);
    return os.str();
}

std::string fullText(const Foam::error& e)
{
    Foam::OStringStream os;
    e.write(os);
    return os.str();
}


//- What a caught FatalIOError said
struct ioErrorInfo
{
    std::string message;
    std::string ioFileName;
    label ioStartLineNumber = -1;
};


//- Read the kernel sub-dictionary from a file with the given text and
//  select the kernel; returns the FatalIOError's full text (fails if none)
std::string kernelError
(
    const std::string& text,
    const label dim,
    std::string* fileName = nullptr,
    ioErrorInfo* caught = nullptr
)
{
    tempFile file(text);
    if (fileName) *fileName = file.path();
    try
    {
        IFstream is(file.path());
        dictionary top(is);
        autoPtr<kernel> k = kernel::New(top.subDict("kernel"), dim);
        ADD_FAILURE() << "no error for\n" << text;
    }
    catch (const Foam::IOerror& e)
    {
        if (caught)
        {
            caught->message = e.message();
            caught->ioFileName = e.ioFileName();
            caught->ioStartLineNumber = e.ioStartLineNumber();
        }
        return fullText(e);
    }
    catch (const Foam::error& e)
    {
        ADD_FAILURE() << "a FatalError, not a FatalIOError:\n" << fullText(e);
        return fullText(e);
    }
    return "";
}

bool contains(const std::string& s, const std::string& what)
{
    return s.find(what) != std::string::npos;
}

} // End anonymous namespace


TEST(inputErrors, unknownKernelNamesValidKernelsFileAndLine)
{
    const std::string text =
        "// kernel with a misspelt type\n"   // line 1
        "kernel\n"                           // line 2
        "{\n"                                // line 3
        "    type    wendlandC3;\n"          // line 4
        "    hdx     1.3;\n"                 // line 5
        "}\n";                               // line 6

    std::string file;
    ioErrorInfo e;
    const std::string msg = kernelError(text, 2, &file, &e);

    EXPECT_TRUE(contains(msg, "wendlandC3")) << msg;
    for (const auto& name : kernelNames())
    {
        EXPECT_TRUE(contains(msg, name)) << "valid kernel " << name
            << " not listed in:\n" << msg;
    }
    EXPECT_TRUE(contains(e.message, "wendlandC2")) << e.message;
    EXPECT_TRUE(contains(e.message, "gaussian")) << e.message;
    EXPECT_TRUE(contains(msg, file)) << "file " << file << " not in:\n" << msg;
    EXPECT_TRUE(contains(e.ioFileName, file)) << e.ioFileName;
    EXPECT_EQ(e.ioStartLineNumber, 4) << msg;
    EXPECT_TRUE(contains(msg, "line 4")) << msg;
}


TEST(inputErrors, negativeHdxNamesHdx)
{
    for (const std::string v : {"-1", "0"})
    {
        const std::string text =
            "kernel\n{\n    type cubicSpline;\n    hdx " + v + ";\n}\n";
        std::string file;
        const std::string msg = kernelError(text, 3, &file);
        EXPECT_TRUE(contains(msg, "hdx")) << msg;
        EXPECT_TRUE(contains(msg, "positive")) << msg;
        EXPECT_TRUE(contains(msg, file)) << msg;
    }
}


TEST(inputErrors, wrongTokenTypeForHdx)
{
    const std::string text =
        "kernel\n"             // 1
        "{\n"                  // 2
        "    type gaussian;\n" // 3
        "    hdx  abc;\n"      // 4
        "}\n";
    const std::string msg = kernelError(text, 2);
    EXPECT_TRUE(contains(msg, "abc")) << msg;
    EXPECT_TRUE(contains(msg, "line 4")) << msg;
}


TEST(inputErrors, badDimensionAndDefaultType)
{
    const std::string msg = kernelError("kernel { hdx 1.3; }\n", 4);
    EXPECT_TRUE(contains(msg, "dimension")) << msg;

    dictionary dict;
    autoPtr<kernel> k = kernel::New(dict, 2);
    EXPECT_EQ(k->type(), word("wendlandC2"));
    EXPECT_DOUBLE_EQ(k->hdx(), 2.0);   // documented default
}
