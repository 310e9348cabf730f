#include "TimeDirectory.H"
#include "ParticleKind.H"
#include "error.H"
#include "fileOps.H"
#include "numberFormat.H"

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace sph
{

const std::vector<std::string>& standardFieldNames()
{
    static const std::vector<std::string> names{"position", "U", "rho", "p", "mass", "h", "phase", "kind"};
    return names;
}

static Dictionary wordListHeader(const std::string& key, const std::vector<std::string>& words)
{
    Dictionary d;
    std::string list = "(";
    for (std::size_t i = 0; i < words.size(); ++i)
    {
        list += (i ? " " : "") + words[i];
    }
    d.set(key, list + ")");
    return d;
}

void writeTimeDirectory(const std::string& caseDir, const std::string& timeName, const ParticleFields& f,
                        const TimeState& time, const FieldFormat& format)
{
    f.checkSizes();
    const std::string finalDir = caseDir + "/" + timeName;
    const std::string tmp = makeTempDirBeside(finalDir);
    try
    {
        writeField(tmp + "/position", "position", timeName, f.position, format);
        writeField(tmp + "/U", "U", timeName, f.U, format);
        writeField(tmp + "/rho", "rho", timeName, f.rho, format);
        writeField(tmp + "/p", "p", timeName, f.p, format);
        writeField(tmp + "/mass", "mass", timeName, f.mass, format);
        writeField(tmp + "/h", "h", timeName, f.h, format);
        const Dictionary phaseHeader = wordListHeader("phaseNames", f.phaseNames);
        writeField(tmp + "/phase", "phase", timeName, f.phase, format, &phaseHeader);
        const Dictionary kindHeader = wordListHeader("kindNames", particleKindNames());
        writeField(tmp + "/kind", "kind", timeName, f.kind, format, &kindHeader);
        for (const auto& e : f.extraScalars)
        {
            writeField(tmp + "/" + e.first, e.first, timeName, e.second, format);
        }
        for (const auto& e : f.extraVectors)
        {
            writeField(tmp + "/" + e.first, e.first, timeName, e.second, format);
        }

        fs::create_directory(tmp + "/uniform");
        std::string t =
            "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
            "    location    \"" + timeName + "/uniform\";\n    object      time;\n}\n\n";
        t += "value           " + formatScalar(time.value) + ";\n";
        t += "name            \"" + timeName + "\";\n";
        t += "index           " + std::to_string(time.index) + ";\n";
        t += "deltaT          " + formatScalar(time.deltaT) + ";\n";
        t += "nParticles      " + std::to_string(f.size()) + ";\n";
        writeFileAtomic(tmp + "/uniform/time", t);
    }
    catch (...)
    {
        std::error_code ec;
        fs::remove_all(tmp, ec);
        throw;
    }
    commitDirectory(tmp, finalDir);
}

static std::vector<std::string> wordListFrom(const Dictionary& header, const std::string& key,
                                             const std::string& file)
{
    if (!header.found(key))
    {
        throw FatalIOError("Header of \"" + file + "\" has no '" + key + "' list", file, header.startLine(), key);
    }
    return header.get<std::vector<std::string>>(key);
}

ParticleFields readTimeDirectory(const std::string& caseDir, const std::string& timeName, TimeState* time)
{
    const std::string dir = caseDir + "/" + timeName;
    if (!isDirectory(dir))
    {
        throw FatalError("Time directory \"" + dir + "\" does not exist");
    }
    ParticleFields f;
    f.position = readField<Vector>(dir + "/position");
    f.U = readField<Vector>(dir + "/U");
    f.rho = readField<double>(dir + "/rho");
    f.p = readField<double>(dir + "/p");
    f.mass = readField<double>(dir + "/mass");
    f.h = readField<double>(dir + "/h");
    Dictionary phaseHeader;
    f.phase = readField<int>(dir + "/phase", &phaseHeader);
    f.phaseNames = wordListFrom(phaseHeader, "phaseNames", dir + "/phase");
    Dictionary kindHeader;
    f.kind = readField<int>(dir + "/kind", &kindHeader);
    if (wordListFrom(kindHeader, "kindNames", dir + "/kind") != particleKindNames())
    {
        throw FatalIOError("The kind names in \"" + dir + "/kind\" differ from this version's", dir + "/kind",
                           kindHeader.startLine(), "kindNames");
    }

    // Fields a model added: every other field file in the directory.
    const auto& standard = standardFieldNames();
    std::vector<fs::path> others;
    for (const auto& entry : fs::directory_iterator(dir))
    {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() && name[0] != '.'
            && std::find(standard.begin(), standard.end(), name) == standard.end())
        {
            others.push_back(entry.path());
        }
    }
    std::sort(others.begin(), others.end());
    for (const auto& path : others)
    {
        // Files that are not field files (a README, a note) are not ours to read.
        const std::string start = readFile(path.string()).substr(0, 4096);
        if (start.find("FoamFile") == std::string::npos)
        {
            continue;
        }
        const Dictionary header = readFieldHeader(path.string());
        const std::string cls = header.getOrDefault<std::string>("class", "");
        if (cls == "scalarField")
        {
            f.extraScalars[path.filename().string()] = readField<double>(path.string());
        }
        else if (cls == "vectorField")
        {
            f.extraVectors[path.filename().string()] = readField<Vector>(path.string());
        }
    }
    f.checkSizes();
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        if (f.kind[i] < 0 || f.kind[i] >= nParticleKinds || f.phase[i] < 0
            || static_cast<std::size_t>(f.phase[i]) >= f.phaseNames.size())
        {
            throw FatalError("Particle " + std::to_string(i) + " in \"" + dir + "\" has kind "
                             + std::to_string(f.kind[i]) + " and phase " + std::to_string(f.phase[i])
                             + ", outside the names listed in the kind and phase headers");
        }
    }

    if (time)
    {
        *time = TimeState();
        const std::string timeFile = dir + "/uniform/time";
        if (isFile(timeFile))
        {
            const Dictionary t = Dictionary::read(timeFile);
            time->value = t.get<double>("value");
            time->index = t.getOrDefault<long>("index", 0);
            time->deltaT = t.getOrDefault<double>("deltaT", 0);
        }
        else
        {
            time->value = std::stod(timeName);
        }
    }
    return f;
}

} // namespace sph
