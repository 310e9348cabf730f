#include "VTKParticleWriter.H"
#include "ParticleKind.H"
#include "error.H"
#include "fileOps.H"
#include "numberFormat.H"
#include "timeSelection.H"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numeric>
#include <unistd.h>

namespace fs = std::filesystem;

namespace sph
{

namespace
{

vtkSmartPointer<vtkDoubleArray> scalarArray(const std::string& name, const std::vector<double>& v)
{
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name.c_str());
    a->SetNumberOfComponents(1);
    a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
    std::copy(v.begin(), v.end(), a->GetPointer(0));
    return a;
}

vtkSmartPointer<vtkDoubleArray> vectorArray(const std::string& name, const std::vector<Vector>& v)
{
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name.c_str());
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
    double* out = a->GetPointer(0);
    for (const Vector& x : v)
    {
        *out++ = x.x;
        *out++ = x.y;
        *out++ = x.z;
    }
    return a;
}

vtkSmartPointer<vtkIntArray> labelArray(const std::string& name, const std::vector<int>& v)
{
    auto a = vtkSmartPointer<vtkIntArray>::New();
    a->SetName(name.c_str());
    a->SetNumberOfComponents(1);
    a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
    std::copy(v.begin(), v.end(), a->GetPointer(0));
    return a;
}

vtkSmartPointer<vtkStringArray> stringArray(const std::string& name, const std::vector<std::string>& words)
{
    auto a = vtkSmartPointer<vtkStringArray>::New();
    a->SetName(name.c_str());
    for (const auto& w : words)
    {
        a->InsertNextValue(w);
    }
    return a;
}

vtkSmartPointer<vtkDataArray> pointArray(const ParticleFields& f, const std::string& name)
{
    if (name == "U") return vectorArray(name, f.U);
    if (name == "rho") return scalarArray(name, f.rho);
    if (name == "p") return scalarArray(name, f.p);
    if (name == "mass") return scalarArray(name, f.mass);
    if (name == "h") return scalarArray(name, f.h);
    if (name == "phase") return labelArray(name, f.phase);
    if (name == "kind") return labelArray(name, f.kind);
    const auto s = f.extraScalars.find(name);
    if (s != f.extraScalars.end()) return scalarArray(name, s->second);
    return vectorArray(name, f.extraVectors.at(name));
}

// Points, one vertex cell per particle (so ParaView draws them without a
// Glyph filter), the point arrays and the field data ParaView reads.
vtkSmartPointer<vtkPolyData> makePolyData(const ParticleFields& f, const std::vector<std::string>& arrays,
                                          double time)
{
    const auto n = static_cast<vtkIdType>(f.size());
    vtkNew<vtkPoints> points;
    points->SetData(vectorArray("Points", f.position));

    // Offsets 0..n and connectivity 0..n-1 given at once: much faster than
    // n calls of InsertNextCell for large particle counts.
    vtkNew<vtkIdTypeArray> offsets;
    offsets->SetNumberOfValues(n + 1);
    std::iota(offsets->GetPointer(0), offsets->GetPointer(0) + n + 1, vtkIdType(0));
    vtkNew<vtkIdTypeArray> connectivity;
    connectivity->SetNumberOfValues(n);
    std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + n, vtkIdType(0));
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);

    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(points);
    pd->SetVerts(verts);
    for (const auto& name : arrays)
    {
        pd->GetPointData()->AddArray(pointArray(f, name));
    }

    vtkNew<vtkDoubleArray> timeValue;  // the name ParaView looks for
    timeValue->SetName("TimeValue");
    timeValue->InsertNextValue(time);
    pd->GetFieldData()->AddArray(timeValue);
    pd->GetFieldData()->AddArray(stringArray("PhaseNames", f.phaseNames));
    pd->GetFieldData()->AddArray(stringArray("KindNames", particleKindNames()));
    return pd;
}

// A hidden name in the same folder, unique per process and call, so that the
// rename onto the final name is atomic and concurrent runs do not collide.
fs::path tempPathFor(const fs::path& final)
{
    static std::atomic<unsigned> counter{0};
    return final.parent_path()
        / ("." + final.filename().string() + ".tmp" + std::to_string(::getpid()) + "." + std::to_string(counter++));
}

std::string jsonEscape(const std::string& s)
{
    std::string out;
    for (const char c : s)
    {
        if (c == '"' || c == '\\')
        {
            out += '\\';
        }
        out += c;
    }
    return out;
}

} // namespace

VTKParticleWriter::VTKParticleWriter(std::string outputDir, std::string caseName, bool ascii,
                                     std::vector<std::string> fields)
    : outputDir_(std::move(outputDir)), caseName_(std::move(caseName)), ascii_(ascii), fields_(std::move(fields))
{
}

std::string VTKParticleWriter::fileName(const std::string& timeName) const
{
    return caseName_ + "_" + timeName + ".vtp";
}

std::string VTKParticleWriter::seriesFileName() const
{
    return caseName_ + ".vtp.series";
}

bool VTKParticleWriter::selected(const std::string& name) const
{
    return fields_.empty() || std::find(fields_.begin(), fields_.end(), name) != fields_.end();
}

std::vector<std::string> VTKParticleWriter::arrayNames(const ParticleFields& f, const std::string& timeName) const
{
    std::vector<std::string> all{"U", "rho", "p", "mass", "h", "phase", "kind"};
    for (const auto& e : f.extraScalars)
    {
        all.push_back(e.first);
    }
    for (const auto& e : f.extraVectors)
    {
        all.push_back(e.first);
    }
    for (const auto& name : fields_)
    {
        // position is always written: it is the points themselves.
        if (name != "position" && std::find(all.begin(), all.end(), name) == all.end())
        {
            std::string valid = "position";
            for (const auto& a : all)
            {
                valid += " " + a;
            }
            throw FatalError("Field '" + name + "' given by -fields is not in time " + timeName
                             + ".\nFields there: " + valid);
        }
    }
    std::vector<std::string> names;
    std::copy_if(all.begin(), all.end(), std::back_inserter(names), [this](const std::string& n) { return selected(n); });
    return names;
}

std::string VTKParticleWriter::write(const ParticleFields& f, double time, const std::string& timeName) const
{
    f.checkSizes();
    const auto pd = makePolyData(f, arrayNames(f, timeName), time);

    std::error_code ec;
    fs::create_directories(outputDir_, ec);
    if (ec)
    {
        throw FatalError("Cannot create \"" + outputDir_ + "\": " + ec.message());
    }
    const fs::path final = fs::path(outputDir_) / fileName(timeName);
    const fs::path tmp = tempPathFor(final);

    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(pd);
    writer->SetFileName(tmp.c_str());
    writer->SetHeaderTypeToUInt64();  // blocks over 4 GiB stay addressable
    if (ascii_)
    {
        writer->SetDataModeToAscii();
        writer->SetCompressorTypeToNone();
    }
    else
    {
        // Raw (not base64) appended data, zlib-compressed: the smallest files,
        // and what ParaView itself writes.
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff();
        writer->SetCompressorTypeToZLib();
    }
    if (writer->Write() != 1 || writer->GetErrorCode() != 0)
    {
        fs::remove(tmp, ec);
        throw FatalError("Writing VTK file \"" + final.string() + "\" failed (disk full or not writable?)");
    }
    fs::rename(tmp, final, ec);
    if (ec)
    {
        std::error_code ec2;
        fs::remove(tmp, ec2);
        throw FatalError("Cannot rename \"" + tmp.string() + "\" onto \"" + final.string() + "\": " + ec.message());
    }
    return final.string();
}

std::vector<VTKSeriesEntry> VTKParticleWriter::seriesEntries(const std::vector<VTKSeriesEntry>& known) const
{
    std::map<std::string, double> times;  // name -> time; later sources win
    const std::string seriesPath = outputDir_ + "/" + seriesFileName();
    std::map<std::string, double> listed;
    if (isFile(seriesPath))
    {
        for (const auto& e : parseSeriesJson(readFile(seriesPath)))
        {
            listed[e.name] = e.time;
        }
    }
    const std::string prefix = caseName_ + "_";
    const std::string suffix = ".vtp";
    std::error_code ec;
    if (isDirectory(outputDir_))
    {
        for (const auto& entry : fs::directory_iterator(outputDir_, ec))
        {
            // Only <case>_<time>.vtp: hidden temporary files and other
            // cases' files (whose middle part is no time name) are skipped.
            const std::string name = entry.path().filename().string();
            double value = 0;
            if (entry.is_regular_file() && name.size() > prefix.size() + suffix.size()
                && name.compare(0, prefix.size(), prefix) == 0
                && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0
                && isTimeName(name.substr(prefix.size(), name.size() - prefix.size() - suffix.size()), value))
            {
                const auto it = listed.find(name);
                times[name] = it != listed.end() ? it->second : value;
            }
        }
    }
    for (const auto& e : known)
    {
        times[e.name] = e.time;
    }
    std::vector<VTKSeriesEntry> entries;
    for (const auto& t : times)
    {
        entries.push_back({t.first, t.second});
    }
    std::stable_sort(entries.begin(), entries.end(),
                     [](const VTKSeriesEntry& a, const VTKSeriesEntry& b) { return a.time < b.time; });
    return entries;
}

std::string VTKParticleWriter::writeSeries(const std::vector<VTKSeriesEntry>& known) const
{
    const std::string path = outputDir_ + "/" + seriesFileName();
    writeFileAtomic(path, seriesJson(seriesEntries(known)));
    return path;
}

std::string seriesJson(const std::vector<VTKSeriesEntry>& entries)
{
    std::string s = "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    for (std::size_t i = 0; i < entries.size(); ++i)
    {
        // formatScalar: the shortest text that reads back to the same double.
        s += "    { \"name\" : \"" + jsonEscape(entries[i].name) + "\", \"time\" : "
             + formatScalar(entries[i].time) + " }" + (i + 1 < entries.size() ? ",\n" : "\n");
    }
    return s + "  ]\n}\n";
}

namespace
{

// Just enough JSON for a series file: the objects of the "files" array,
// each with a string "name" and a number "time".
class SeriesScanner
{
public:
    explicit SeriesScanner(const std::string& t) : t_(t) {}

    bool parse(std::vector<VTKSeriesEntry>& out)
    {
        const std::size_t files = t_.find("\"files\"");
        if (files == std::string::npos)
        {
            return false;
        }
        pos_ = files + 7;
        if (!expect(':') || !expect('['))
        {
            return false;
        }
        if (peek() == ']')
        {
            return true;
        }
        do
        {
            VTKSeriesEntry e{"", 0};
            bool haveName = false, haveTime = false;
            if (!expect('{'))
            {
                return false;
            }
            do
            {
                std::string key;
                if (!string(key) || !expect(':'))
                {
                    return false;
                }
                if (key == "name")
                {
                    haveName = string(e.name);
                }
                else if (key == "time")
                {
                    haveTime = number(e.time);
                }
                else
                {
                    return false;
                }
            } while (accept(','));
            if (!expect('}') || !haveName || !haveTime)
            {
                return false;
            }
            out.push_back(e);
        } while (accept(','));
        return expect(']');
    }

private:
    const std::string& t_;
    std::size_t pos_ = 0;

    char peek()
    {
        while (pos_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[pos_])))
        {
            ++pos_;
        }
        return pos_ < t_.size() ? t_[pos_] : '\0';
    }
    bool accept(char c)
    {
        if (peek() != c)
        {
            return false;
        }
        ++pos_;
        return true;
    }
    bool expect(char c) { return accept(c); }
    bool string(std::string& s)
    {
        if (!accept('"'))
        {
            return false;
        }
        for (; pos_ < t_.size() && t_[pos_] != '"'; ++pos_)
        {
            if (t_[pos_] == '\\' && pos_ + 1 < t_.size())
            {
                ++pos_;
            }
            s += t_[pos_];
        }
        return accept('"');
    }
    bool number(double& v)
    {
        peek();
        const char* begin = t_.c_str() + pos_;
        char* end = nullptr;
        v = std::strtod(begin, &end);
        pos_ += static_cast<std::size_t>(end - begin);
        return end != begin;
    }
};

} // namespace

std::vector<VTKSeriesEntry> parseSeriesJson(const std::string& text)
{
    std::vector<VTKSeriesEntry> entries;
    if (!SeriesScanner(text).parse(entries))
    {
        entries.clear();
    }
    return entries;
}

std::vector<std::string> parseWordList(const std::string& text)
{
    std::vector<std::string> words;
    std::string w;
    for (const char c : text + " ")
    {
        if (std::isspace(static_cast<unsigned char>(c)) || c == '(' || c == ')' || c == ',')
        {
            if (!w.empty())
            {
                words.push_back(w);
            }
            w.clear();
        }
        else
        {
            w += c;
        }
    }
    return words;
}

} // namespace sph
