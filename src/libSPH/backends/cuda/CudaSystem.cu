// The CUDA backend: the particles live on the GPU for the whole run; the
// step does there what SPHSystem does with OpenMP (cells, multiphase passes,
// interactions, time scheme, reductions), through the same per-particle
// functions. Only the time step (one number) and the check (one index) come
// back each step; fields come back when they are written or sampled.
#include "CellList.H"
#include "CudaEvaluator.cuh"
#include "CudaSystem.H"
#include "DeviceArray.cuh"
#include "OpenBoundaries.H"
#include "OpenBoundaryState.H"
#include "ParticleKind.H"
#include "ParticleShifting.H"
#include "XsphAdvection.H"
#include "TaitEquationOfState.H"
#include "ThrustScratch.cuh"
#include "TimeSchemeUpdates.H"
#include "VariableSmoothingLength.H"
#include "error.H"

#include <cub/device/device_radix_sort.cuh>
#include <thrust/binary_search.h>
#include <thrust/execution_policy.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/transform_reduce.h>

#include <cfloat>
#include <cmath>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

namespace sph
{

namespace
{

constexpr int block = 256;

int blocks(std::size_t n) { return static_cast<int>((n + block - 1) / block); }

// ---- element-wise kernels ----------------------------------------------

__global__ void cellKeysKernel(NeighbourGrid grid, const Vector* x, int n, unsigned* keys, int* index)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        keys[i] = static_cast<unsigned>(grid.cellOf(x[i]));
        index[i] = i;
    }
}

__global__ void neighbourListKernel(NeighbourGrid grid, const Vector* x, int n, double radius, int* entries,
                                    int capacity, int* count)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        count[i] = grid.fillNeighbourList(i, x[i], x, radius, entries, capacity, n);
    }
}

__global__ void shiftKernel(Vector* x, const Vector* shift, int n)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        x[i] += shift[i];
    }
}

template<class T>
__global__ void gatherKernel(const T* src, const int* order, int n, T* dst)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        dst[i] = src[order[i]];
    }
}

__global__ void equationOfStateKernel(int n, const double* rho, const int* phase, const Vector* u, PhaseTable phases,
                                      double* p, double* c, Vector* uViscous)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        const PhaseConstants& ph = phases[phase[i]];
        const TaitEquationOfState eos(ph.rho0, ph.gamma, ph.B);
        p[i] = eos.pressure(rho[i]);
        c[i] = eos.soundSpeed(rho[i]);
        uViscous[i] = u[i];
    }
}

__global__ void bodyForceKernel(int n, const int* kind, Vector body, Vector* ace)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n && isFluidKind(kind[i]))
    {
        ace[i] += body;
    }
}

// backgroundPressure: the pressure the pair terms see, p - p_b(x) ...
__global__ void gaugePressureKernel(int n, const Vector* x, const double* p, BackgroundPressure b, double* pGauge)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        pGauge[i] = p[i] - backgroundPressureAt(b, x[i]);
    }
}

// ... and -grad p_b / rho on the fluid particles.
__global__ void backgroundAccelerationKernel(int n, const Vector* x, const int* kind, const double* rho,
                                             BackgroundPressure b, Vector* ace)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n && isFluidKind(kind[i]))
    {
        ace[i] += backgroundPressureAcceleration(b, x[i], rho[i]);
    }
}

__global__ void smoothingLengthKernel(int n, const int* kind, const double* rhoHat, SmoothingLengthCoefficients c,
                                      double logG, double h0, double* h)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n && isFluidKind(kind[i]))
    {
        h[i] = bandwidthFactor(c, rhoHat[i], logG) * h0;  // eq. 20
    }
}

struct ShiftInputs
{
    bool enabled = false;
    ShiftingCoefficients coeffs;
    const Vector* gradC = nullptr;
    const double* divR = nullptr;
    const Vector* normal = nullptr;  // null without the tangential option
    const VelocityGradient* gradU = nullptr;  // null without correctVelocity
    const Vector* xsph = nullptr;  // null without advectionVelocity xsph
    double xsphEpsilon = 0;
};

__device__ Vector particleShift(const ShiftInputs& s, int i, bool fluid, double h, const Vector& u, double dt)
{
    if (!s.enabled || !fluid)
    {
        return Vector();
    }
    return shiftingDisplacement(s.coeffs, h, mag(u), dt, s.gradC[i], s.divR[i], s.normal ? s.normal[i] : Vector());
}

__device__ Vector particleShiftVelocityChange(const ShiftInputs& s, int i, const Vector& dr)
{
    return s.gradU ? shiftedVelocityChange(dr, s.gradU[i]) : Vector();
}

__device__ Vector particleXsphShift(const ShiftInputs& s, int i, double dt)
{
    return s.xsph ? xsphDisplacement(s.xsphEpsilon, dt, s.xsph[i]) : Vector();
}

struct State
{
    Vector* x;
    Vector* u;
    double* rho;
};

struct ConstState
{
    const Vector* x;
    const Vector* u;
    const double* rho;
};

__global__ void bufferZoneKernel(int n, const Vector* x, const int* kind, const OpenBoundaryZone* zones, int nZones,
                                 double tolerance, int* zoneOf)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        const bool buffer = kind[i] == static_cast<int>(ParticleKind::inlet) || kind[i] == static_cast<int>(ParticleKind::outlet);
        zoneOf[i] = buffer ? bufferZoneOf(x[i], zones, nZones, tolerance) : -1;
    }
}

__global__ void predictorKernel(int n, bool dynamicWalls, double dt, ConstState s, const int* kind, const Vector* ace,
                                const double* arho, PeriodicBox box, State out)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        const ParticleUpdate r = symplecticPredictor(kind[i], dynamicWalls, dt, s.x[i], s.u[i], s.rho[i],
                                                     ace[i], arho[i], box);
        out.x[i] = r.x;
        out.u[i] = r.u;
        out.rho[i] = r.rho;
    }
}

__global__ void correctorKernel(int n, bool dynamicWalls, double dt, ConstState s, const double* rhoHalf,
                                const int* kind, const int* phase, const double* h, PhaseTable phases,
                                const Vector* ace, const double* arho, ShiftInputs shift, PeriodicBox box, State out)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        const bool fluid = isFluidKind(kind[i]);
        const Vector dr = particleShift(shift, i, fluid, h[i], s.u[i], dt);
        const ParticleUpdate r = symplecticCorrector(kind[i], dynamicWalls, dt, phases[phase[i]].rho0, s.x[i], s.u[i],
                                                     s.rho[i], rhoHalf[i], ace[i], arho[i],
                                                     dr + particleXsphShift(shift, i, dt), box);
        out.x[i] = r.x;
        out.u[i] = r.u + particleShiftVelocityChange(shift, i, dr);
        out.rho[i] = r.rho;
    }
}

__global__ void verletKernel(int n, bool dynamicWalls, bool euler, double dt, ConstState s, const Vector* uPrev,
                             const double* rhoPrev, const int* kind, const int* phase, const double* h,
                             PhaseTable phases, const Vector* ace, const double* arho, ShiftInputs shift,
                             PeriodicBox box, State out)
{
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
    {
        const bool fluid = isFluidKind(kind[i]);
        const Vector dr = particleShift(shift, i, fluid, h[i], s.u[i], dt);
        const ParticleUpdate r = verletUpdate(kind[i], dynamicWalls, euler, dt, phases[phase[i]].rho0, s.x[i], s.u[i],
                                              s.rho[i], uPrev[i], rhoPrev[i], ace[i], arho[i],
                                              dr + particleXsphShift(shift, i, dt), box);
        out.x[i] = r.x;
        out.u[i] = r.u + particleShiftVelocityChange(shift, i, dr);
        out.rho[i] = r.rho;
    }
}

// ---- reductions (thrust over particle indices) ---------------------------

struct Box
{
    Vector lo, hi;
};

struct BoxOf
{
    const Vector* x;
    __host__ __device__ Box operator()(int i) const { return {x[i], x[i]}; }
};

struct BoxUnion
{
    __host__ __device__ Box operator()(const Box& a, const Box& b) const
    {
        Box r;
        for (int k = 0; k < 3; ++k)
        {
            r.lo[k] = a.lo[k] < b.lo[k] ? a.lo[k] : b.lo[k];
            r.hi[k] = a.hi[k] > b.hi[k] ? a.hi[k] : b.hi[k];
        }
        return r;
    }
};

struct Limits
{
    double force, acoustic, hMin;
};

struct LimitsOf
{
    const int* kind;
    const double* h;
    const Vector* ace;
    const double* c;
    const double* sigma;
    __host__ __device__ Limits operator()(int i) const
    {
        if (!isFluidKind(kind[i]))
        {
            return {DBL_MAX, DBL_MAX, h[i]};
        }
        const StepLimits l = particleStepLimits(h[i], ace[i], c[i], sigma[i]);
        return {l.force, l.acoustic, h[i]};
    }
};

struct LimitsMin
{
    __host__ __device__ Limits operator()(const Limits& a, const Limits& b) const
    {
        return {a.force < b.force ? a.force : b.force, a.acoustic < b.acoustic ? a.acoustic : b.acoustic,
                a.hMin < b.hMin ? a.hMin : b.hMin};
    }
};

struct LogSum
{
    double sum;
    long count;
};

struct LogOf
{
    const int* kind;
    const double* rhoHat;
    __host__ __device__ LogSum operator()(int i) const
    {
        return isFluidKind(kind[i]) ? LogSum{log(rhoHat[i]), 1} : LogSum{0, 0};
    }
};

struct LogAdd
{
    __host__ __device__ LogSum operator()(const LogSum& a, const LogSum& b) const
    {
        return {a.sum + b.sum, a.count + b.count};
    }
};

struct ValueOf
{
    const double* v;
    __host__ __device__ double operator()(int i) const { return v[i]; }
};

struct CountOf
{
    const int* v;
    __host__ __device__ int operator()(int i) const { return v[i]; }
};

// How far the particles moved since their lists were filled (to the
// nearest periodic image, squared) and the longest list: whether the
// lists still serve.
struct ListDrift
{
    double displacement2;
    int count;
};

struct DriftOf
{
    const Vector* listed;
    const Vector* x;
    const int* count;
    PeriodicBox box;
    __host__ __device__ ListDrift operator()(int i) const
    {
        const Vector d = x[i] - listed[i];
        return ListDrift{magSqr(d - box.nearestImageOffset(d)), count[i]};
    }
};

struct DriftMax
{
    __host__ __device__ ListDrift operator()(const ListDrift& a, const ListDrift& b) const
    {
        return ListDrift{a.displacement2 > b.displacement2 ? a.displacement2 : b.displacement2,
                         a.count > b.count ? a.count : b.count};
    }
};

struct Max
{
    __host__ __device__ double operator()(double a, double b) const { return a > b ? a : b; }
    __host__ __device__ int operator()(int a, int b) const { return a > b ? a : b; }
};

struct BadIndexOf
{
    ConstState s;
    PeriodicBox box;
    Vector lo, hi;
    __host__ __device__ int operator()(int i) const
    {
        return isBadState(s.x[i], s.u[i], s.rho[i], box, lo, hi) ? i : -1;
    }
};

// Accumulated GPU time per part of the step, from events recorded between
// the parts and read once per step (after the step's own synchronisation),
// so that measuring does not stall the queue.
class PhaseTimer
{
public:
    enum Part { neighbours, interactions, integration, nParts };

    PhaseTimer() { start_ = take(); cudaEventRecord(start_); }
    ~PhaseTimer()
    {
        for (cudaEvent_t e : pool_) cudaEventDestroy(e);
        for (auto& m : marks_) cudaEventDestroy(m.first);
        cudaEventDestroy(start_);
    }

    // The GPU work queued since the previous mark belongs to part p.
    void mark(Part p)
    {
        cudaEvent_t e = take();
        cudaEventRecord(e);
        marks_.push_back({e, p});
    }

    // Adds up the step's parts (waits for the last mark).
    void flush()
    {
        if (marks_.empty())
        {
            return;
        }
        cudaEventSynchronize(marks_.back().first);
        cudaEvent_t last = start_;
        for (auto& m : marks_)
        {
            float ms = 0;
            cudaEventElapsedTime(&ms, last, m.first);
            seconds_[m.second] += 1e-3 * ms;
            last = m.first;
        }
        pool_.push_back(start_);
        start_ = marks_.back().first;
        marks_.pop_back();
        for (auto& m : marks_) pool_.push_back(m.first);
        marks_.clear();
    }

    double seconds(Part p) const { return seconds_[p]; }

private:
    cudaEvent_t take()
    {
        if (!pool_.empty())
        {
            cudaEvent_t e = pool_.back();
            pool_.pop_back();
            return e;
        }
        cudaEvent_t e;
        cudaEventCreate(&e);
        return e;
    }

    cudaEvent_t start_;
    std::vector<std::pair<cudaEvent_t, Part>> marks_;
    std::vector<cudaEvent_t> pool_;
    double seconds_[nParts] = {0, 0, 0};
};

} // namespace

bool cudaDevicePresent(std::string* why)
{
    int n = 0;
    const cudaError_t e = cudaGetDeviceCount(&n);
    if (e != cudaSuccess || n == 0)
    {
        if (why)
        {
            *why = e != cudaSuccess ? std::string("no usable CUDA device (") + cudaGetErrorString(e) + ")"
                                    : std::string("no CUDA device found");
        }
        cudaGetLastError();  // clear the sticky error of a failed probe
        return false;
    }
    return true;
}

class CudaSystem final : public ParticleSystem
{
public:
    CudaSystem(ParticleFields fields, const SolverSettings& settings);
    ~CudaSystem() override;

    StepReport step(long index, double t, const TimeStepLimits& limits,
                    const std::function<double(double)>& adjust) override;
    const ParticleFields& fields() const override;
    ParticleFields fieldsForWrite() const override;
    std::string stepLimitingParticle() const override;
    const RateEvaluator& evaluator() const override { return *hostEvaluator_; }
    std::size_t size() const override { return n_; }
    std::string backendName() const override
    {
        if (!listsOn_)
        {
            return backendName_ + ", pair loops over the cells"
                + (settings_.neighbourList ? " (neighbour lists did not fit the card's memory)" : "");
        }
        return backendName_ + ", pair loops over neighbour lists"
            + (listCapacity_ > 0 ? " (" + std::to_string(listCapacity_) + " entries a particle)" : "");
    }
    std::string timingReport() const override;
    const OpenBoundaryCounts* openBoundaryCounts() const override
    {
        return open_.empty() ? nullptr : &open_.totals();
    }

private:
    // The particles into GPU memory (at the start, and after particles were
    // created and removed at the open boundaries).
    void upload(ParticleFields fields);
    // Open boundaries: the transfer at the planes (planned on the host, applied here).
    void transferOpenBoundaries();
    // The per-step arrays for the current particle count.
    void resizeScratch();
    // Open boundaries: the buffer particles' rho and u from the fluid.
    void updateBuffers(double t);
    double searchRadius() const { return searchRadiusFor(settings_, hostEvaluator_->support(), hMax_); }
    void buildCells(const Vector* x, double radius, bool reorder);
    void buildNeighbourList(const Vector* x);
    bool listServes(const Vector* x);
    int largestNeighbourCount() const;
    void reorder(const int* order, std::size_t count);
    void evaluate(const Vector* x, const Vector* u, double* rho);
    StepReport ratesAndDeltaT(const TimeStepLimits& limits, const std::function<double(double)>& adjust);
    void updateSmoothingLength();
    void shiftingGradient();
    ShiftInputs shiftInputs() const;
    RateInputs inputs(const Vector* x, const Vector* u, const double* rho) const;
    void check(const Vector* x, const Vector* u, const double* rho);
    StepReport symplectic(const TimeStepLimits& limits, const std::function<double(double)>& adjust);
    StepReport verlet(long index, const TimeStepLimits& limits, const std::function<double(double)>& adjust);

    SolverSettings settings_;
    std::unique_ptr<RateEvaluator> hostEvaluator_;  // W and support for sampling; the key
    std::unique_ptr<CudaEvaluator> evaluator_;
    std::string backendName_;
    SystemBounds bounds_;
    std::size_t n_ = 0;
    int ni_ = 0;
    double hMax_ = 0;
    double cellRadius_ = 0;
    bool cellsMatchPositions_ = false;
    NeighbourGrid grid_;

    // the host copy of fields and what never changes on the GPU
    mutable ParticleFields host_;
    mutable bool hostCurrent_ = false;
    std::vector<double> pressureAtStart_;  // as SPHSystem: p is only refreshed when written
    std::map<std::string, std::vector<double>> extraScalars_;
    std::map<std::string, std::vector<Vector>> extraVectors_;

    // particle state, in cell order; order_: the particle's index at upload
    DeviceArray<Vector> x_, u_;
    DeviceArray<double> rho_, m_, h_;
    DeviceArray<int> phase_, kind_, order_;
    DeviceArray<Vector> uPrev_;
    DeviceArray<double> rhoPrev_;
    // open boundaries
    OpenBoundaryTransfer open_;
    DeviceArray<OpenBoundaryZone> zones_;
    DeviceArray<int> zoneOf_;
    DeviceArray<Vector> uInlet_;
    DeviceArray<int> transferOrder_;
    DeviceArray<Vector> transferShift_;
    // neighbour search
    DeviceArray<unsigned> keys_, keysSorted_;
    DeviceArray<int> index_, sorted_, cellStart_;
    DeviceArray<unsigned char> sortTemp_;
    mutable ThrustScratch scratch_;  // the reductions' temporary storage
    DeviceArray<Vector> gatherVector_;
    DeviceArray<double> gatherScalar_;
    DeviceArray<int> gatherInt_;
    // neighbour lists (NeighbourGrid.H): capacity entries per particle
    DeviceArray<int> listEntries_;
    DeviceArray<int> listCount_;
    const Vector* listPositions_ = nullptr;  // the positions the lists were filled at (listedX_)
    DeviceArray<Vector> listedX_;              // a copy of them: later steps move x_ in place
    bool listFromEarlierStep_ = false;         // this step walks a list an earlier step filled
    int listCapacity_ = 0;
    long listBuilds_ = 0;
    bool listRecount_ = false;  // a list overflowed: count again at the next fill
    long listFills_ = 0, listReuses_ = 0, listStepReuses_ = 0;  // for the log
    bool listsOn_ = false;
    // evaluation and scheme scratch
    DeviceArray<double> p_, c_, arho_, sigma_, rhoHat_, divR_;
    DeviceArray<double> pGauge_;  // p - p_b (backgroundPressure)
    DeviceArray<Vector> uViscous_, ace_, gradC_, normal_, colourGradient_, xsph_;
    DeviceArray<VelocityGradient> gradU_;
    DeviceArray<Vector> xHalf_, uHalf_, xNew_, uNew_;
    DeviceArray<double> rhoHalf_, rhoNew_;

    std::unique_ptr<PhaseTimer> timer_;
    long steps_ = 0;
};

CudaSystem::CudaSystem(ParticleFields fields, const SolverSettings& settings)
    : settings_(settings),
      hostEvaluator_(makeRateEvaluator(settings.features)),
      evaluator_(makeCudaEvaluator(settings.features)),
      open_(settings.openBoundaries, settings.dp)
{
    open_.prepare(fields);
    bounds_ = prepareParticles(fields, settings_);
    hMax_ = bounds_.hMax;

    cudaDeviceProp prop;
    int device = 0;
    cudaCheck(cudaGetDevice(&device), "cudaGetDevice");
    cudaCheck(cudaGetDeviceProperties(&prop, device), "cudaGetDeviceProperties");
    std::ostringstream name;
    name << "CUDA, " << prop.name << " (compute capability " << prop.major << '.' << prop.minor << ", "
         << prop.totalGlobalMem / (1024 * 1024) << " MiB), kernels compiled for " << evaluator_->key().name();
    listsOn_ = settings_.neighbourList;
    backendName_ = name.str();

    if (!open_.empty())
    {
        zones_.upload(settings_.openBoundaries.data(), settings_.openBoundaries.size());
    }
    upload(std::move(fields));
    timer_ = std::make_unique<PhaseTimer>();
}

void CudaSystem::upload(ParticleFields fields)
{
    n_ = fields.size();
    if (n_ > static_cast<std::size_t>(INT32_MAX / 2))
    {
        throw FatalError("The CUDA backend indexes particles with int: " + std::to_string(n_) + " is too many");
    }
    ni_ = static_cast<int>(n_);
    x_.upload(fields.position.data(), n_);
    u_.upload(fields.U.data(), n_);
    rho_.upload(fields.rho.data(), n_);
    m_.upload(fields.mass.data(), n_);
    h_.upload(fields.h.data(), n_);
    phase_.upload(fields.phase.data(), n_);
    kind_.upload(fields.kind.data(), n_);
    std::vector<int> order(n_);
    for (std::size_t i = 0; i < n_; ++i)
    {
        order[i] = static_cast<int>(i);
    }
    order_.upload(order.data(), n_);
    if (settings_.timeScheme == TimeScheme::verlet)
    {
        uPrev_.upload(fields.extraVectors.at(verletPreviousVelocityName()).data(), n_);
        rhoPrev_.upload(fields.extraScalars.at(verletPreviousDensityName()).data(), n_);
        fields.extraVectors.erase(verletPreviousVelocityName());
        fields.extraScalars.erase(verletPreviousDensityName());
    }
    if (!open_.empty())
    {
        uInlet_.upload(fields.extraVectors.at(inletVelocityName()).data(), n_);
        fields.extraVectors.erase(inletVelocityName());
    }
    pressureAtStart_ = fields.p;
    extraScalars_ = fields.extraScalars;
    extraVectors_ = fields.extraVectors;
    resizeScratch();
    host_ = std::move(fields);
    hostCurrent_ = false;
    cellsMatchPositions_ = false;
}

void CudaSystem::resizeScratch()
{
    for (auto* a : {&p_, &c_, &arho_, &sigma_, &rhoHalf_, &rhoNew_, &gatherScalar_})
    {
        a->resize(n_);
    }
    for (auto* a : {&uViscous_, &ace_, &xHalf_, &uHalf_, &xNew_, &uNew_, &gatherVector_})
    {
        a->resize(n_);
    }
    keys_.resize(n_);
    keysSorted_.resize(n_);
    index_.resize(n_);
    sorted_.resize(n_);
    gatherInt_.resize(n_);
}

// The plan (OpenBoundaries.H) is made on the host from positions, kinds and
// masses, the only fields that cross; the GPU applies it: every
// per-particle array gathered through the plan's order (order_ goes along,
// so the host-side data indexed by it stays valid), the new inlet
// particles moved one buffer depth back, the kinds replaced.
void CudaSystem::transferOpenBoundaries()
{
    std::vector<Vector> x(n_);
    std::vector<int> kind(n_);
    std::vector<double> m(n_);
    x_.download(x.data());
    kind_.download(kind.data());
    m_.download(m.data());
    const OpenBoundaryPlan plan = open_.plan(x, kind, m);
    if (plan.reorders)
    {
        const std::size_t n = plan.order.size();
        transferOrder_.upload(plan.order.data(), n);
        reorder(transferOrder_.data(), n);
        const std::size_t spawned = n - plan.firstSpawn;
        if (spawned > 0)
        {
            transferShift_.upload(plan.shift.data(), spawned);
            shiftKernel<<<blocks(spawned), block>>>(x_.data() + plan.firstSpawn, transferShift_.data(),
                                                    static_cast<int>(spawned));
            cudaCheck(cudaGetLastError(), "open boundary transfer: moving the new inlet particles");
        }
        n_ = n;
        ni_ = static_cast<int>(n);
        resizeScratch();
        host_.resize(n);  // sizes only: fields() refreshes the host copy when asked for
        // The lists name particles by index: after the reorder they serve
        // no step (neighbourListReuse), the next one fills.
        grid_.list = NeighbourList();
        listPositions_ = nullptr;
    }
    if (plan.kindsChange)
    {
        kind_.upload(plan.kind.data(), n_);
    }
    hostCurrent_ = false;
    cellsMatchPositions_ = false;
}

void CudaSystem::updateBuffers(double t)
{
    zoneOf_.resize(n_);
    bufferZoneKernel<<<blocks(n_), block>>>(ni_, x_.data(), kind_.data(), zones_.data(),
                                            static_cast<int>(settings_.openBoundaries.size()), 0.5 * settings_.dp,
                                            zoneOf_.data());
    cudaCheck(cudaGetLastError(), "open boundary zone kernel");
    equationOfStateKernel<<<blocks(n_), block>>>(ni_, rho_.data(), phase_.data(), u_.data(), settings_.phases,
                                                 p_.data(), c_.data(), uViscous_.data());
    cudaCheck(cudaGetLastError(), "equation of state kernel");
    evaluator_->bufferState(grid_, inputs(x_.data(), u_.data(), rho_.data()), settings_.phases, zones_.data(),
                            zoneOf_.data(), settings_.g + settings_.bodyForce, hMax_, uInlet_.data(), t,
                            rho_.data(), u_.data());
}

CudaSystem::~CudaSystem() = default;

// Cells for positions x: keys, a stable radix sort (cub), cell ranges by
// binary search. reorder: the particles themselves are put in cell order.
void CudaSystem::buildCells(const Vector* x, double radius, bool reorderParticles)
{
    cellRadius_ = radius;
    const Box box = thrust::transform_reduce(thrust::cuda::par(scratch_), thrust::counting_iterator<int>(0),
                                             thrust::counting_iterator<int>(ni_), BoxOf{x},
                                             Box{Vector(DBL_MAX, DBL_MAX, DBL_MAX), Vector(-DBL_MAX, -DBL_MAX, -DBL_MAX)},
                                             BoxUnion());
    Vector lo = box.lo, hi = box.hi;
    if (settings_.dimensions < 3)
    {
        lo.z = hi.z = 0;
    }
    const NeighbourGrid g = CellList::geometry(lo, hi, radius, settings_.periodic, settings_.dimensions);
    const int nCells = g.n[0] * g.n[1] * g.n[2];
    cellKeysKernel<<<blocks(n_), block>>>(g, x, ni_, keys_.data(), index_.data());
    cudaCheck(cudaGetLastError(), "cell keys kernel");
    int endBit = 1;
    while (endBit < 32 && (1u << endBit) <= static_cast<unsigned>(nCells))
    {
        ++endBit;
    }
    std::size_t tempBytes = 0;
    cub::DeviceRadixSort::SortPairs(nullptr, tempBytes, keys_.data(), keysSorted_.data(), index_.data(),
                                    sorted_.data(), ni_, 0, endBit);
    if (tempBytes > sortTemp_.size())
    {
        sortTemp_.resize(tempBytes);
    }
    cudaCheck(cub::DeviceRadixSort::SortPairs(sortTemp_.data(), tempBytes, keys_.data(), keysSorted_.data(),
                                              index_.data(), sorted_.data(), ni_, 0, endBit),
              "radix sort of the cell keys");
    cellStart_.resize(static_cast<std::size_t>(nCells) + 1);
    // par_nosync: the ranges are only read by later kernels on the stream.
    thrust::lower_bound(thrust::cuda::par_nosync, keysSorted_.data(), keysSorted_.data() + n_,
                        thrust::counting_iterator<unsigned>(0),
                        thrust::counting_iterator<unsigned>(static_cast<unsigned>(nCells) + 1), cellStart_.data());
    grid_ = g;
    grid_.cellStart = cellStart_.data();
    if (reorderParticles)
    {
        reorder(sorted_.data(), n_);
        grid_.sorted = nullptr;  // the particles are in cell order now
        x = x_.data();           // the reordered positions (reorder is only asked for x_)
    }
    else
    {
        grid_.sorted = sorted_.data();
    }
    buildNeighbourList(x);
}

// The list's capacity follows the largest count: measured at the first
// build (and after the particle count changed) and every
// listCheckInterval builds (one host synchronisation each), grown by a
// quarter when exceeded; meanwhile a particle with more neighbours than
// the capacity walks the cells, so a full list costs time, never a pair.
void CudaSystem::buildNeighbourList(const Vector* x)
{
    constexpr long listCheckInterval = 64;
    grid_.list = NeighbourList();
    listPositions_ = nullptr;
    if (!listsOn_)
    {
        return;
    }
    listCount_.resize(n_);
    auto fill = [&](int capacity) {
        neighbourListKernel<<<blocks(n_), block>>>(grid_, x, ni_, cellRadius_, listEntries_.data(), capacity,
                                                   listCount_.data());
        cudaCheck(cudaGetLastError(), "neighbour list kernel");
    };
    auto publish = [&] {
        grid_.list = NeighbourList{listEntries_.data(), listCount_.data(), listCapacity_, ni_, cellRadius_};
        listedX_.resize(n_);
        cudaCheck(cudaMemcpyAsync(listedX_.data(), x, n_ * sizeof(Vector), cudaMemcpyDeviceToDevice),
                  "copy of the listed positions");
        listPositions_ = listedX_.data();
        ++listFills_;
    };
    const std::size_t capacityNow = static_cast<std::size_t>(listCapacity_);
    if (listCapacity_ > 0 && listEntries_.size() >= capacityNow * n_)
    {
        fill(listCapacity_);
        const bool recount = ++listBuilds_ % listCheckInterval == 0 || listRecount_;
        listRecount_ = false;
        if (!recount || largestNeighbourCount() <= listCapacity_)
        {
            publish();
            return;
        }
    }
    else
    {
        fill(0);  // counts only
    }
    const int largest = largestNeighbourCount();
    const std::size_t capacity = static_cast<std::size_t>(largest + largest / 4 + 4);
    const std::size_t entries = capacity * (n_ + n_ / 8);  // room for open boundaries' new particles
    std::size_t freeBytes = 0, totalBytes = 0;
    cudaCheck(cudaMemGetInfo(&freeBytes, &totalBytes), "cudaMemGetInfo");
    if (entries * sizeof(int) > listEntries_.size() * sizeof(int) + freeBytes / 2)
    {
        // Lists this long would take half the card's free memory: the cells alone.
        listsOn_ = false;
        listEntries_.deallocate();
        return;
    }
    if (listEntries_.size() < capacity * n_)
    {
        listEntries_.deallocate();  // not kept: no copy of the old lists beside the new
        listEntries_.resize(entries);
    }
    listCapacity_ = static_cast<int>(capacity);
    fill(listCapacity_);
    publish();
}

// Whether the lists filled at the step's start (or, with
// neighbourListReuse, at an earlier step) serve positions x (the half step,
// or this step's start): every pair within the support at x was within the lists' radius
// where they were filled if no particle moved by more than half the
// slack, and no list overflowed (an overflowing particle walks cells that
// were built for the old positions). One reduction and one number back
// to the host, against a second sort and fill.
bool CudaSystem::listServes(const Vector* x)
{
    if (!grid_.list.entries || !listPositions_)
    {
        return false;
    }
    const ListDrift d = thrust::transform_reduce(thrust::cuda::par(scratch_), thrust::counting_iterator<int>(0),
                                                 thrust::counting_iterator<int>(ni_),
                                                 DriftOf{listPositions_, x, listCount_.data(), settings_.periodic},
                                                 ListDrift{0, 0}, DriftMax());
    if (d.count > listCapacity_)
    {
        listRecount_ = true;
        return false;
    }
    // h_var: the pilot density's walks reach the support at h0
    const double h = settings_.variableSmoothingLength ? std::max(hMax_, settings_.h0) : hMax_;
    const double needed = hostEvaluator_->support() * h + 2 * std::sqrt(d.displacement2);
    return needed < grid_.list.radius * (1 - 1e-12);
}

int CudaSystem::largestNeighbourCount() const
{
    return thrust::transform_reduce(thrust::cuda::par(scratch_), thrust::counting_iterator<int>(0),
                                    thrust::counting_iterator<int>(ni_), CountOf{listCount_.data()}, 0, Max());
}

// Every per-particle array: particle k becomes a copy of particle
// order[k], k < count (the cell sort: a permutation; an open-boundary
// transfer: kept particles and copies). The per-step scratch is not
// resized here.
void CudaSystem::reorder(const int* order, std::size_t count)
{
    const int nk = static_cast<int>(count);
    auto gather = [&](auto& a, auto& scratch) {
        if (a.size() == n_)  // uPrev_, rhoPrev_, uInlet_ are empty where unused
        {
            scratch.resize(count);
            gatherKernel<<<blocks(count), block>>>(a.data(), order, nk, scratch.data());
            a.swap(scratch);
        }
    };
    for (DeviceArray<Vector>* a : {&x_, &u_, &uPrev_, &uInlet_})
    {
        gather(*a, gatherVector_);
    }
    for (DeviceArray<double>* a : {&rho_, &m_, &h_, &rhoPrev_})
    {
        gather(*a, gatherScalar_);
    }
    for (DeviceArray<int>* a : {&phase_, &kind_, &order_})
    {
        gather(*a, gatherInt_);
    }
    cudaCheck(cudaGetLastError(), "reordering the particles");
}

RateInputs CudaSystem::inputs(const Vector* x, const Vector* u, const double* rho) const
{
    RateInputs in;
    in.n = ni_;
    in.x = x;
    in.u = u;
    in.rho = rho;
    in.p = p_.data();
    in.c = c_.data();
    in.m = m_.data();
    in.h = h_.data();
    in.phase = phase_.data();
    in.kind = kind_.data();
    in.uViscous = uViscous_.data();
    return in;
}

void CudaSystem::evaluate(const Vector* x, const Vector* u, double* rho)
{
    if (!(cellsMatchPositions_ && x == x_.data()))
    {
        if (listServes(x))
        {
            ++listReuses_;
        }
        else
        {
            buildCells(x, searchRadius(), false);
        }
        timer_->mark(PhaseTimer::neighbours);
    }
    cellsMatchPositions_ = false;
    const PhaseTable& phases = settings_.phases;
    equationOfStateKernel<<<blocks(n_), block>>>(ni_, rho, phase_.data(), u, phases, p_.data(), c_.data(),
                                                 uViscous_.data());
    cudaCheck(cudaGetLastError(), "equation of state kernel");
    const RateInputs in = inputs(x, u, rho);
    const RateCoefficients k = rateCoefficientsOf(settings_.g + settings_.bodyForce, settings_.densityDiffusionDelta,
                                                   hMax_, phases);
    if (settings_.features.boundary == BoundaryChoice::noSlip)
    {
        evaluator_->wallState(grid_, in, phases, k, WallOutputs{p_.data(), rho, uViscous_.data()});
    }
    RateInputs momentumIn = in;
    if (settings_.backgroundPressure)
    {
        pGauge_.resize(n_);
        gaugePressureKernel<<<blocks(n_), block>>>(ni_, x, p_.data(), settings_.background, pGauge_.data());
        cudaCheck(cudaGetLastError(), "gauge pressure kernel");
        momentumIn.p = pGauge_.data();
    }
    evaluator_->rates(grid_, momentumIn, phases, k, RateOutputs{ace_.data(), arho_.data(), sigma_.data()});
    if (settings_.surfaceTension)
    {
        colourGradient_.resize(n_);
        evaluator_->surfaceTension(grid_, in, hMax_, settings_.surfaceTensionSigma, colourGradient_.data(),
                                   ace_.data());
    }
    bodyForceKernel<<<blocks(n_), block>>>(ni_, kind_.data(), settings_.g + settings_.bodyForce, ace_.data());
    cudaCheck(cudaGetLastError(), "body force kernel");
    if (settings_.backgroundPressure)
    {
        backgroundAccelerationKernel<<<blocks(n_), block>>>(ni_, x, kind_.data(), rho, settings_.background,
                                                             ace_.data());
        cudaCheck(cudaGetLastError(), "background pressure kernel");
    }
    timer_->mark(PhaseTimer::interactions);
}

StepReport CudaSystem::ratesAndDeltaT(const TimeStepLimits& limits, const std::function<double(double)>& adjust)
{
    evaluate(x_.data(), u_.data(), rho_.data());
    std::string limitedBy;
    double dt = 0;
    double viscousLimit = 0;
    if (limits.adjust)
    {
        const Limits l = thrust::transform_reduce(
            thrust::cuda::par(scratch_), thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(ni_),
            LimitsOf{kind_.data(), h_.data(), ace_.data(), c_.data(), sigma_.data()},
            Limits{DBL_MAX, DBL_MAX, DBL_MAX}, LimitsMin());
        dt = combineStepLimits(limits, l.force, l.acoustic, l.hMin, bounds_, limitedBy, &viscousLimit);
    }
    else
    {
        dt = combineStepLimits(limits, 0, 0, 0, bounds_, limitedBy, &viscousLimit);
    }
    return adjustedStep(dt, limitedBy, adjust, viscousLimit);
}

void CudaSystem::updateSmoothingLength()
{
    rhoHat_.resize(n_);
    evaluator_->pilotDensity(grid_, inputs(x_.data(), u_.data(), rho_.data()), settings_.h0, rhoHat_.data());
    const LogSum s = thrust::transform_reduce(thrust::cuda::par(scratch_), thrust::counting_iterator<int>(0),
                                              thrust::counting_iterator<int>(ni_), LogOf{kind_.data(), rhoHat_.data()},
                                              LogSum{0, 0}, LogAdd());
    if (s.count == 0)
    {
        return;
    }
    const double logG = s.sum / static_cast<double>(s.count);  // eq. 19
    smoothingLengthKernel<<<blocks(n_), block>>>(ni_, kind_.data(), rhoHat_.data(), settings_.smoothingLengthCoeffs,
                                                 logG, settings_.h0, h_.data());
    cudaCheck(cudaGetLastError(), "smoothing length kernel");
    hMax_ = thrust::transform_reduce(thrust::cuda::par(scratch_), thrust::counting_iterator<int>(0),
                                     thrust::counting_iterator<int>(ni_), ValueOf{h_.data()}, 0.0, Max());
    timer_->mark(PhaseTimer::interactions);
    if (listFromEarlierStep_ ? !listServes(x_.data()) : hostEvaluator_->support() * hMax_ > cellRadius_)
    {
        // h grew past the cells' slack (or, on an earlier step's list, past
        // what its slack still covers): larger cells for the same positions.
        buildCells(x_.data(), searchRadius(), false);
        timer_->mark(PhaseTimer::neighbours);
    }
}

void CudaSystem::shiftingGradient()
{
    gradC_.resize(n_);
    divR_.resize(n_);
    const bool tangential = settings_.shiftingCoeffs.tangentialAtInterface;
    const bool correct = settings_.shiftingCoeffs.correctVelocity;
    normal_.resize(tangential ? n_ : 0);
    gradU_.resize(correct ? n_ : 0);
    xsph_.resize(settings_.xsph ? n_ : 0);
    evaluator_->shiftingGradient(grid_, inputs(x_.data(), u_.data(), rho_.data()), hMax_,
                                 {gradC_.data(), divR_.data(), tangential ? normal_.data() : nullptr,
                                  correct ? gradU_.data() : nullptr, settings_.xsph ? xsph_.data() : nullptr});
    timer_->mark(PhaseTimer::interactions);
}

ShiftInputs CudaSystem::shiftInputs() const
{
    ShiftInputs s;
    s.enabled = settings_.shifting;
    s.coeffs = settings_.shiftingCoeffs;
    s.gradC = gradC_.data();
    s.divR = divR_.data();
    s.normal = normal_.size() == n_ ? normal_.data() : nullptr;
    s.gradU = gradU_.size() == n_ ? gradU_.data() : nullptr;
    s.xsph = xsph_.size() == n_ ? xsph_.data() : nullptr;
    s.xsphEpsilon = settings_.xsphEpsilon;
    return s;
}

void CudaSystem::check(const Vector* x, const Vector* u, const double* rho)
{
    const int bad = thrust::transform_reduce(thrust::cuda::par(scratch_), thrust::counting_iterator<int>(0),
                                             thrust::counting_iterator<int>(ni_),
                                             BadIndexOf{ConstState{x, u, rho}, settings_.periodic, bounds_.allowedMin,
                                                        bounds_.allowedMax},
                                             -1, Max());
    if (bad < 0)
    {
        return;
    }
    const std::size_t s = static_cast<std::size_t>(bad);
    Vector xs, us;
    double rhos;
    cudaCheck(cudaMemcpy(&xs, x + s, sizeof(Vector), cudaMemcpyDeviceToHost), "copy from the GPU");
    cudaCheck(cudaMemcpy(&us, u + s, sizeof(Vector), cudaMemcpyDeviceToHost), "copy from the GPU");
    cudaCheck(cudaMemcpy(&rhos, rho + s, sizeof(double), cudaMemcpyDeviceToHost), "copy from the GPU");
    throw FatalError(badParticleMessage(fields(), settings_, s, xs, us, rhos, bounds_));
}

StepReport CudaSystem::step(long index, double t, const TimeStepLimits& limits,
                            const std::function<double(double)>& adjust)
{
    if (!open_.empty() && index % settings_.openBoundaryTransferInterval == 0)
    {
        transferOpenBoundaries();
    }
    hostCurrent_ = false;
    // neighbourListReuse: an earlier step's list serves while no particle
    // has moved by more than half its slack (listServes); the particles
    // then keep that step's cell order. An open-boundary transfer that
    // reorders and creates particles drops the lists (transferOpenBoundaries):
    // the step after it fills; one that changes kinds only keeps them (a
    // list holds neighbours of every kind).
    listFromEarlierStep_ = settings_.neighbourListReuse && listServes(x_.data());
    if (listFromEarlierStep_)
    {
        ++listStepReuses_;
    }
    else
    {
        buildCells(x_.data(), searchRadius(), true);
    }
    cellsMatchPositions_ = true;
    timer_->mark(PhaseTimer::neighbours);
    if (!open_.empty())
    {
        updateBuffers(t);
        timer_->mark(PhaseTimer::interactions);
    }
    if (settings_.variableSmoothingLength)
    {
        updateSmoothingLength();
    }
    if (settings_.shifting || settings_.xsph)
    {
        shiftingGradient();
    }
    const StepReport r = settings_.timeScheme == TimeScheme::symplectic ? symplectic(limits, adjust)
                                                                        : verlet(index, limits, adjust);
    timer_->flush();
    ++steps_;
    return r;
}

StepReport CudaSystem::symplectic(const TimeStepLimits& limits, const std::function<double(double)>& adjust)
{
    const bool dynamicWalls = settings_.features.boundary == BoundaryChoice::dynamic;
    const StepReport report = ratesAndDeltaT(limits, adjust);
    const double dt = report.deltaT;
    predictorKernel<<<blocks(n_), block>>>(ni_, dynamicWalls, dt, ConstState{x_.data(), u_.data(), rho_.data()},
                                           kind_.data(), ace_.data(), arho_.data(), settings_.periodic,
                                           State{xHalf_.data(), uHalf_.data(), rhoHalf_.data()});
    cudaCheck(cudaGetLastError(), "predictor kernel");
    timer_->mark(PhaseTimer::integration);
    evaluate(xHalf_.data(), uHalf_.data(), rhoHalf_.data());
    correctorKernel<<<blocks(n_), block>>>(ni_, dynamicWalls, dt, ConstState{x_.data(), u_.data(), rho_.data()},
                                           rhoHalf_.data(), kind_.data(), phase_.data(), h_.data(), settings_.phases,
                                           ace_.data(), arho_.data(), shiftInputs(), settings_.periodic,
                                           State{xNew_.data(), uNew_.data(), rhoNew_.data()});
    cudaCheck(cudaGetLastError(), "corrector kernel");
    check(xNew_.data(), uNew_.data(), rhoNew_.data());
    x_.swap(xNew_);
    u_.swap(uNew_);
    rho_.swap(rhoNew_);
    timer_->mark(PhaseTimer::integration);
    return report;
}

StepReport CudaSystem::verlet(long index, const TimeStepLimits& limits, const std::function<double(double)>& adjust)
{
    const bool dynamicWalls = settings_.features.boundary == BoundaryChoice::dynamic;
    const StepReport report = ratesAndDeltaT(limits, adjust);
    const double dt = report.deltaT;
    const bool euler = index % verletEulerInterval(settings_.verletCorrectorInterval, dt, report.viscousLimit) == 0;
    verletKernel<<<blocks(n_), block>>>(ni_, dynamicWalls, euler, dt, ConstState{x_.data(), u_.data(), rho_.data()},
                                        uPrev_.data(), rhoPrev_.data(), kind_.data(), phase_.data(), h_.data(),
                                        settings_.phases, ace_.data(), arho_.data(), shiftInputs(), settings_.periodic,
                                        State{xNew_.data(), uNew_.data(), rhoNew_.data()});
    cudaCheck(cudaGetLastError(), "Verlet kernel");
    check(xNew_.data(), uNew_.data(), rhoNew_.data());
    uPrev_.swap(u_);  // the level now current becomes the previous one
    rhoPrev_.swap(rho_);
    x_.swap(xNew_);
    u_.swap(uNew_);
    rho_.swap(rhoNew_);
    timer_->mark(PhaseTimer::integration);
    return report;
}

const ParticleFields& CudaSystem::fields() const
{
    if (hostCurrent_)
    {
        return host_;
    }
    x_.download(host_.position.data());
    u_.download(host_.U.data());
    rho_.download(host_.rho.data());
    m_.download(host_.mass.data());
    h_.download(host_.h.data());
    phase_.download(host_.phase.data());
    kind_.download(host_.kind.data());
    std::vector<int> order(n_);
    order_.download(order.data());
    for (std::size_t k = 0; k < n_; ++k)
    {
        host_.p[k] = pressureAtStart_[static_cast<std::size_t>(order[k])];
    }
    for (const auto& [name, values] : extraScalars_)
    {
        std::vector<double>& v = host_.extraScalars[name];
        for (std::size_t k = 0; k < n_; ++k) v[k] = values[static_cast<std::size_t>(order[k])];
    }
    for (const auto& [name, values] : extraVectors_)
    {
        std::vector<Vector>& v = host_.extraVectors[name];
        for (std::size_t k = 0; k < n_; ++k) v[k] = values[static_cast<std::size_t>(order[k])];
    }
    if (!open_.empty())
    {
        std::vector<Vector>& v = host_.extraVectors[inletVelocityName()];
        v.resize(n_);
        uInlet_.download(v.data());
    }
    if (settings_.timeScheme == TimeScheme::verlet)
    {
        std::vector<Vector>& up = host_.extraVectors[verletPreviousVelocityName()];
        std::vector<double>& rp = host_.extraScalars[verletPreviousDensityName()];
        up.resize(n_);
        rp.resize(n_);
        uPrev_.download(up.data());
        rhoPrev_.download(rp.data());
    }
    hostCurrent_ = true;
    return host_;
}

std::string CudaSystem::stepLimitingParticle() const
{
    const ParticleFields& f = fields();
    std::vector<Vector> ace(f.size());
    std::vector<double> c(f.size()), sigma(f.size());
    ace_.download(ace.data());
    c_.download(c.data());
    sigma_.download(sigma.data());
    return stepLimitingParticleMessage(f, f.h, ace, c, sigma);
}

ParticleFields CudaSystem::fieldsForWrite() const
{
    return withPressureFromDensity(fields(), settings_);
}

std::string CudaSystem::timingReport() const
{
    const double total = timer_->seconds(PhaseTimer::neighbours) + timer_->seconds(PhaseTimer::interactions)
        + timer_->seconds(PhaseTimer::integration);
    if (steps_ == 0 || total <= 0)
    {
        return "";
    }
    std::ostringstream os;
    os.precision(3);
    os << "GPU time per step (" << steps_ << " steps, " << n_ << " particles): " << 1e3 * total / steps_ << " ms = "
       << "neighbour search " << 100 * timer_->seconds(PhaseTimer::neighbours) / total << " %, interactions "
       << 100 * timer_->seconds(PhaseTimer::interactions) / total << " %, integration and reductions "
       << 100 * timer_->seconds(PhaseTimer::integration) / total << " %; "
       << static_cast<double>(n_) * steps_ / total << " particle-steps/s\n";
    if (listFills_ > 0)
    {
        os << "Neighbour lists: filled " << listFills_ << " times in " << steps_ << " steps; the step's list served "
           << listReuses_ << " half steps";
        if (settings_.neighbourListReuse)
        {
            os << "; " << listStepReuses_ << " steps walked an earlier step's list";
        }
        os << "\n";
    }
    return os.str();
}

std::unique_ptr<ParticleSystem> makeCudaSystem(ParticleFields fields, const SolverSettings& settings)
{
    return std::make_unique<CudaSystem>(std::move(fields), settings);
}

} // namespace sph
