#include "ParticleFields.H"
#include "ParticleKind.H"
#include "error.H"

namespace sph
{

void ParticleFields::resize(std::size_t n)
{
    position.resize(n);
    U.resize(n);
    rho.resize(n);
    p.resize(n);
    mass.resize(n);
    h.resize(n);
    phase.resize(n);
    kind.resize(n);
    for (auto& f : extraScalars)
    {
        f.second.resize(n);
    }
    for (auto& f : extraVectors)
    {
        f.second.resize(n);
    }
}

void ParticleFields::reserve(std::size_t n)
{
    position.reserve(n);
    U.reserve(n);
    rho.reserve(n);
    p.reserve(n);
    mass.reserve(n);
    h.reserve(n);
    phase.reserve(n);
    kind.reserve(n);
}

void ParticleFields::append(const Vector& x, const Vector& u, double rho_, double p_, double m,
                            double h_, int ph, int k)
{
    position.push_back(x);
    U.push_back(u);
    rho.push_back(rho_);
    p.push_back(p_);
    mass.push_back(m);
    h.push_back(h_);
    phase.push_back(ph);
    kind.push_back(k);
    for (auto& f : extraScalars)
    {
        f.second.push_back(0);
    }
    for (auto& f : extraVectors)
    {
        f.second.push_back(Vector());
    }
}

template<class T>
static void permuteOne(std::vector<T>& v, const std::vector<int>& order)
{
    std::vector<T> out(order.size());
    const long n = static_cast<long>(order.size());
#pragma omp parallel for schedule(static)
    for (long k = 0; k < n; ++k)
    {
        out[static_cast<std::size_t>(k)] = v[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])];
    }
    v.swap(out);
}

void ParticleFields::permute(const std::vector<int>& order)
{
    select(order);
}

void ParticleFields::select(const std::vector<int>& order)
{
    permuteOne(position, order);
    permuteOne(U, order);
    permuteOne(rho, order);
    permuteOne(p, order);
    permuteOne(mass, order);
    permuteOne(h, order);
    permuteOne(phase, order);
    permuteOne(kind, order);
    for (auto& f : extraScalars)
    {
        permuteOne(f.second, order);
    }
    for (auto& f : extraVectors)
    {
        permuteOne(f.second, order);
    }
}

void ParticleFields::checkSizes() const
{
    const std::size_t n = size();
    auto check = [n](const std::string& name, std::size_t m) {
        if (m != n)
        {
            throw FatalError("Particle field '" + name + "' has " + std::to_string(m)
                             + " values but there are " + std::to_string(n) + " particles");
        }
    };
    check("U", U.size());
    check("rho", rho.size());
    check("p", p.size());
    check("mass", mass.size());
    check("h", h.size());
    check("phase", phase.size());
    check("kind", kind.size());
    for (const auto& f : extraScalars)
    {
        check(f.first, f.second.size());
    }
    for (const auto& f : extraVectors)
    {
        check(f.first, f.second.size());
    }
}

std::vector<std::size_t> ParticleFields::countByKind() const
{
    std::vector<std::size_t> count(nParticleKinds, 0);
    for (int k : kind)
    {
        if (k >= 0 && k < nParticleKinds)
        {
            ++count[static_cast<std::size_t>(k)];
        }
    }
    return count;
}

} // namespace sph
