// PackedRecordCursor on the device (ParticleRates.H): the position a walk
// reads for candidate j and the record the pair body then takes are j's,
// word for word, for the double and the float records, also where the
// walk read other candidates' positions between two bodies (the cursor's
// head belongs to the candidate read last); the float records' split
// positions (hi and lo halves of the head's words) come back whole.
// Exit 77 (skipped) without a GPU.
#include "ParticleRates.H"
#include "gpuTestDevice.cuh"

#include <cstdio>
#include <cstring>
#include <cuda_runtime.h>
#include <vector>

using namespace sph;

namespace
{

constexpr int nRecords = 997;
constexpr int nVisits = 4096;

// The k-th candidate of the visit sequence: scattered, with repeats.
__host__ __device__ int candidate(int k) { return int((long(k) * 7919 + 13) % nRecords); }

// Each thread reads the positions of two candidates, as a walk reads
// candidates out of range, then the position and the record of a third.
template<class R>
__global__ void visit(const PackedParticleOf<R>* P, Vector* positions, PackedParticleOf<R>* records)
{
    const int k = blockIdx.x * blockDim.x + threadIdx.x;
    if (k >= nVisits)
    {
        return;
    }
    const PackedRecordCursor<R> cursor{P};
    const Vector skipped = positionValue(cursor[candidate(k + 1)]) + positionValue(cursor[candidate(k + 2)]);
    const int j = candidate(k);
    positions[k] = positionValue(cursor[j]);  // the float records' split position, whole again
    records[k] = cursor.record(j);
    // keeps the skipped reads from being optimised away, without changing the result
    if (skipped.x == -1e300)
    {
        records[k].phase = -1;
    }
}

template<class R>
PackedParticleOf<R> recordNumber(int j)
{
    PackedParticleOf<R> p{};  // no padding (ParticleRates.H): memcmp compares fields only
    p.x = PackedPosition<R>(Vector(0.001 * j, -0.002 * j, 1 + 0.003 * j));
    p.h = R(0.01 + 1e-5 * j);
    p.u = VectorT<R>(R(0.1 * j), R(-0.2 * j), R(0.3 * j));
    p.rho = R(1000 + j);
    p.p = R(-5.0 * j);
    p.c = R(20 + 0.01 * j);
    p.m = R(0.5 + 1e-3 * j);
    p.phase = j % 3;
    p.kind = j % 5;
    return p;
}

template<class R>
int check(const char* name)
{
    std::vector<PackedParticleOf<R>> host(nRecords);
    for (int j = 0; j < nRecords; ++j)
    {
        host[j] = recordNumber<R>(j);
    }
    PackedParticleOf<R>* P = nullptr;
    PackedParticleOf<R>* records = nullptr;
    Vector* positions = nullptr;
    if (cudaMalloc(&P, nRecords * sizeof(PackedParticleOf<R>)) != cudaSuccess
        || cudaMalloc(&records, nVisits * sizeof(PackedParticleOf<R>)) != cudaSuccess
        || cudaMalloc(&positions, nVisits * sizeof(Vector)) != cudaSuccess)
    {
        std::printf("cudaMalloc failed\n");
        return 1;
    }
    cudaMemcpy(P, host.data(), nRecords * sizeof(PackedParticleOf<R>), cudaMemcpyHostToDevice);
    visit<R><<<(nVisits + 127) / 128, 128>>>(P, positions, records);
    std::vector<PackedParticleOf<R>> gotRecords(nVisits);
    std::vector<Vector> gotPositions(nVisits);
    cudaError_t err = cudaMemcpy(gotRecords.data(), records, nVisits * sizeof(PackedParticleOf<R>),
                                 cudaMemcpyDeviceToHost);
    if (err == cudaSuccess)
    {
        err = cudaMemcpy(gotPositions.data(), positions, nVisits * sizeof(Vector), cudaMemcpyDeviceToHost);
    }
    cudaFree(P);
    cudaFree(records);
    cudaFree(positions);
    if (err != cudaSuccess)
    {
        std::printf("kernel failed: %s\n", cudaGetErrorString(err));
        return 1;
    }
    int wrong = 0;
    for (int k = 0; k < nVisits; ++k)
    {
        const PackedParticleOf<R>& want = host[candidate(k)];
        const Vector wantX = positionValue(want.x);
        const bool same = std::memcmp(&gotRecords[k], &want, sizeof want) == 0
            && std::memcmp(&gotPositions[k], &wantX, sizeof(Vector)) == 0;
        wrong += same ? 0 : 1;
    }
    std::printf("%-6s records of %zu bytes, %d visits: %d not the candidate's own %s\n", name,
                sizeof(PackedParticleOf<R>), nVisits, wrong, wrong ? "FAILED" : "ok");
    return wrong ? 1 : 0;
}

} // namespace

int main()
{
    if (!gpuPresent())
    {
        return skippedTest;
    }
    const int failures = check<double>("double") + check<float>("float");
    std::printf("%d passed, %d failed\n", 2 - failures, failures);
    return failures ? 1 : 0;
}
