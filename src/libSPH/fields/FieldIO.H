#pragma once
// One particle field per file, in OpenFOAM's format: a FoamFile header, the
// element count, then the list in ascii or binary ("N\n(" raw bytes ")").
// Classes: scalarField (double), labelField (int32), vectorField (3 doubles).
#include "Dictionary.H"
#include "Vector.H"

#include <string>
#include <vector>

namespace sph
{

enum class WriteFormat
{
    ascii,
    binary
};

struct FieldFormat
{
    WriteFormat format = WriteFormat::ascii;
    int precision = 0;  // ascii significant digits; 0 = shortest exact text
};

WriteFormat writeFormatFromName(const std::string& name);  // throws std::invalid_argument
const char* writeFormatName(WriteFormat f);

// Writes directly to path (callers that need atomicity write into a
// temporary directory: see TimeDirectory.H). extraHeader entries are
// added to the FoamFile header (e.g. phaseNames).
template<class T>
void writeField(const std::string& path, const std::string& object, const std::string& location,
                const std::vector<T>& values, const FieldFormat& format,
                const Dictionary* extraHeader = nullptr);

// Reads a field, checking its class; a malformed file is a FatalIOError with
// the file, the line and the field name. header receives the FoamFile entries.
template<class T>
std::vector<T> readField(const std::string& path, Dictionary* header = nullptr);

// Only the header (to find a field's class without reading the data).
Dictionary readFieldHeader(const std::string& path);

template<class T> const char* fieldClassName();

} // namespace sph
