#include "LineSampler.H"
#include "NoSlipWall.H"
#include "ParticleKind.H"
#include "ShepardInterpolator.H"

#include <memory>
#include "error.H"
#include "fileOps.H"
#include "numberFormat.H"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace sph
{

namespace
{

const std::vector<std::string>& standardScalars()
{
    static const std::vector<std::string> n{"rho", "p", "mass", "h", "phase"};
    return n;
}

// Where a requested field's values are: a standard field or an extra one.
struct FieldSource
{
    const std::vector<double>* scalar = nullptr;
    const std::vector<int>* label = nullptr;  // phase, averaged as a number
    const std::vector<Vector>* vector = nullptr;
};

bool findField(const ParticleFields& f, const std::string& name, FieldSource& s)
{
    s = FieldSource();
    if (name == "U") s.vector = &f.U;
    else if (name == "rho") s.scalar = &f.rho;
    else if (name == "p") s.scalar = &f.p;
    else if (name == "mass") s.scalar = &f.mass;
    else if (name == "h") s.scalar = &f.h;
    else if (name == "phase") s.label = &f.phase;
    else if (auto it = f.extraScalars.find(name); it != f.extraScalars.end()) s.scalar = &it->second;
    else if (auto iv = f.extraVectors.find(name); iv != f.extraVectors.end()) s.vector = &iv->second;
    else return false;
    return true;
}

} // namespace

LineSampler::LineSampler(const Dictionary& dict) : log_(&std::cout)
{
    dict.getChoiceOrDefault("setFormat", {"raw"}, "raw");
    if (dict.found("interpolationScheme"))
    {
        dict.get<std::string>("interpolationScheme");
    }

    fieldNames_ = dict.get<std::vector<std::string>>("fields");
    const Entry& fe = dict.lookupEntry("fields");
    dictName_ = dict.name();
    fieldsFile_ = fe.fileName();
    fieldsLine_ = fe.line();
    if (fieldNames_.empty())
    {
        dict.fatal("fields", "Entry 'fields' in dictionary " + dict.name() + " names no field");
    }
    for (std::size_t i = 0; i < fieldNames_.size(); ++i)
    {
        if (std::find(fieldNames_.begin(), fieldNames_.begin() + static_cast<long>(i), fieldNames_[i])
            != fieldNames_.begin() + static_cast<long>(i))
        {
            dict.fatal("fields", "Field '" + fieldNames_[i] + "' appears twice in entry 'fields' of dictionary "
                                     + dict.name());
        }
    }
    sets_ = SampleSet::readSets(dict, "sets");
}

std::vector<std::string> LineSampler::validFieldNames(const ParticleFields& f)
{
    std::vector<std::string> n{"U"};
    n.insert(n.end(), standardScalars().begin(), standardScalars().end());
    for (const auto& e : f.extraScalars)
    {
        n.push_back(e.first);
    }
    for (const auto& e : f.extraVectors)
    {
        n.push_back(e.first);
    }
    return n;
}

void LineSampler::checkFields(const ParticleFields& f) const
{
    for (const auto& name : fieldNames_)
    {
        FieldSource s;
        if (!findField(f, name, s))
        {
            const auto valid = validFieldNames(f);
            std::string list;
            for (const auto& v : valid)
            {
                list += "    " + v + "\n";
            }
            throw FatalIOError("Unknown field '" + name + "' in entry 'fields' of dictionary " + dictName_
                                   + "\n\nValid fields are :\n" + std::to_string(valid.size()) + "\n(\n" + list + ")",
                               fieldsFile_, fieldsLine_, "fields");
        }
    }
}

std::vector<LineSampler::Result> LineSampler::sample(const RunState& state)
{
    const ParticleFields& f = state.fields;
    checkFields(f);

    std::vector<std::string> scalarNames, vectorNames;
    std::vector<FieldSource> scalarSources, vectorSources;
    for (const auto& name : fieldNames_)
    {
        FieldSource s;
        findField(f, name, s);
        if (s.vector)
        {
            vectorNames.push_back(name);
            vectorSources.push_back(s);
        }
        else
        {
            scalarNames.push_back(name);
            scalarSources.push_back(s);
        }
    }

    const ShepardInterpolator interp(f, state.kernelW, state.kernelSupport, state.periodic, state.dimensions);
    std::vector<ShepardInterpolator::Weight> w;

    // No-slip walls: U near a wall is the field the wall model defines, with
    // each wall particle's velocity mirrored about its own from the fluid
    // average there (NoSlipWall.H). The other fields stay fluid-only.
    std::unique_ptr<ShepardInterpolator> withWalls;
    std::vector<Vector> wallU;
    if (state.noSlipWalls)
    {
        withWalls = std::make_unique<ShepardInterpolator>(f, state.kernelW, state.kernelSupport, state.periodic,
                                                          state.dimensions, true);
        wallU = f.U;
        for (std::size_t j = 0; j < f.size(); ++j)
        {
            if (isBoundaryKind(f.kind[j]))
            {
                const double sumW = interp.weights(f.position[j], w);
                Vector mean;
                for (const auto& wj : w)
                {
                    mean += wj.w * f.U[static_cast<std::size_t>(wj.particle)];
                }
                wallU[j] = sumW > 0 ? noSlipWallVelocity(f.U[j], mean / sumW) : f.U[j];
            }
        }
    }
    std::vector<ShepardInterpolator::Weight> ww;
    std::vector<Result> results;
    for (std::size_t si = 0; si < sets_.size(); ++si)
    {
        const SampleSet& set = sets_[si];
        Result r;
        r.set = si;
        r.scalarNames = scalarNames;
        r.vectorNames = vectorNames;
        r.scalars.resize(scalarNames.size());
        r.vectors.resize(vectorNames.size());
        for (std::size_t pi = 0; pi < set.points().size(); ++pi)
        {
            const double sum = interp.weights(set.points()[pi], w);
            if (!(sum > 0))
            {
                continue;
            }
            r.points.push_back(pi);
            for (std::size_t k = 0; k < scalarSources.size(); ++k)
            {
                const FieldSource& s = scalarSources[k];
                double a = 0;
                for (const auto& wj : w)
                {
                    const std::size_t j = static_cast<std::size_t>(wj.particle);
                    a += (s.scalar ? (*s.scalar)[j] : static_cast<double>((*s.label)[j])) * wj.w;
                }
                r.scalars[k].push_back(a / sum);
            }
            for (std::size_t k = 0; k < vectorSources.size(); ++k)
            {
                const std::vector<Vector>& v = *vectorSources[k].vector;
                Vector a;
                if (withWalls && &v == &f.U)
                {
                    const double sumAll = withWalls->weights(set.points()[pi], ww);
                    for (const auto& wj : ww)
                    {
                        a += wj.w * wallU[static_cast<std::size_t>(wj.particle)];
                    }
                    r.vectors[k].push_back(a / sumAll);
                    continue;
                }
                for (const auto& wj : w)
                {
                    a += wj.w * v[static_cast<std::size_t>(wj.particle)];
                }
                r.vectors[k].push_back(a / sum);
            }
        }
        const std::size_t left = set.points().size() - r.points.size();
        if (left > 0 && warned_.insert(set.name()).second)
        {
            *log_ << "--> FOAM Warning : set '" << set.name() << "': " << left << " of " << set.points().size()
                  << " points have no fluid particle within the kernel support and are left out"
                     " (warned once per set)\n";
        }
        results.push_back(std::move(r));
    }
    return results;
}

std::vector<std::string> LineSampler::fileNames(const Result& r) const
{
    std::vector<std::string> names;
    for (const auto* list : {&r.scalarNames, &r.vectorNames})
    {
        if (!list->empty())
        {
            std::string n = sets_[r.set].name();
            for (const auto& f : *list)
            {
                n += "_" + f;
            }
            names.push_back(n + ".xy");
        }
    }
    return names;
}

std::string LineSampler::rawText(const Result& r, bool vectors) const
{
    const SampleSet& set = sets_[r.set];
    std::string text;
    for (std::size_t k = 0; k < r.points.size(); ++k)
    {
        set.appendCoordinate(text, r.points[k]);
        if (vectors)
        {
            for (const auto& field : r.vectors)
            {
                for (int c = 0; c < 3; ++c)
                {
                    text += ' ';
                    appendScalar(text, field[k][c]);
                }
            }
        }
        else
        {
            for (const auto& field : r.scalars)
            {
                text += ' ';
                appendScalar(text, field[k]);
            }
        }
        text += '\n';
    }
    return text;
}

std::vector<std::string> LineSampler::write(const std::vector<Result>& results, const std::string& dir) const
{
    namespace fs = std::filesystem;
    const std::string tmp = makeTempDirBeside(dir);
    std::vector<std::string> written;
    try
    {
        for (const Result& r : results)
        {
            const auto names = fileNames(r);
            std::size_t n = 0;
            for (bool vectors : {false, true})
            {
                if ((vectors ? r.vectorNames : r.scalarNames).empty())
                {
                    continue;
                }
                const std::string text = rawText(r, vectors);
                const std::string path = tmp + "/" + names[n++];
                std::ofstream os(path, std::ios::binary);
                os.write(text.data(), static_cast<std::streamsize>(text.size()));
                os.close();
                if (!os)
                {
                    throw FatalError("Cannot write file \"" + path + "\" (disk full?)");
                }
                written.push_back(dir + "/" + names[n - 1]);
            }
        }
        commitDirectory(tmp, dir);
    }
    catch (...)
    {
        std::error_code ec;
        fs::remove_all(tmp, ec);
        throw;
    }
    return written;
}

} // namespace sph
