#pragma once
// A typed buffer in GPU memory (RAII), and the one check of CUDA calls:
// an error becomes a FatalError naming the call.
#include "error.H"

#include <cuda_runtime.h>
#include <string>
#include <utility>

namespace sph
{

inline void cudaCheck(cudaError_t e, const char* what)
{
    if (e != cudaSuccess)
    {
        throw FatalError(std::string("CUDA: ") + what + ": " + cudaGetErrorString(e));
    }
}

template<class T>
class DeviceArray
{
public:
    DeviceArray() = default;
    explicit DeviceArray(std::size_t n) { resize(n); }
    ~DeviceArray() { deallocate(); }
    DeviceArray(const DeviceArray&) = delete;
    DeviceArray& operator=(const DeviceArray&) = delete;
    DeviceArray(DeviceArray&& o) noexcept : p_(o.p_), n_(o.n_), capacity_(o.capacity_)
    {
        o.p_ = nullptr;
        o.n_ = 0;
        o.capacity_ = 0;
    }

    // Contents are not kept. The buffer only grows (with an eighth of
    // headroom after the first allocation): open boundaries change the
    // particle count every few transfers, and a cudaFree synchronises the
    // device.
    void resize(std::size_t n)
    {
        if (n > capacity_)
        {
            const std::size_t capacity = capacity_ == 0 ? n : n + n / 8;
            deallocate();
            cudaCheck(cudaMalloc(reinterpret_cast<void**>(&p_), capacity * sizeof(T)),
                      ("allocating " + std::to_string(capacity * sizeof(T)) + " bytes").c_str());
            capacity_ = capacity;
        }
        n_ = n;
    }

    // Gives the memory back (size 0).
    void deallocate()
    {
        if (p_)
        {
            cudaFree(p_);
        }
        p_ = nullptr;
        n_ = 0;
        capacity_ = 0;
    }

    void upload(const T* host, std::size_t n)
    {
        resize(n);
        cudaCheck(cudaMemcpy(p_, host, n * sizeof(T), cudaMemcpyHostToDevice), "copy to the GPU");
    }

    void download(T* host) const
    {
        cudaCheck(cudaMemcpy(host, p_, n_ * sizeof(T), cudaMemcpyDeviceToHost), "copy from the GPU");
    }

    void swap(DeviceArray& o) noexcept
    {
        std::swap(p_, o.p_);
        std::swap(n_, o.n_);
        std::swap(capacity_, o.capacity_);
    }

    T* data() { return p_; }
    const T* data() const { return p_; }
    std::size_t size() const { return n_; }

private:
    T* p_ = nullptr;
    std::size_t n_ = 0;
    std::size_t capacity_ = 0;
};

} // namespace sph
