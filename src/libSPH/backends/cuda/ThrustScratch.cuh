#pragma once
// Temporary storage for thrust's algorithms, kept between calls. With
// thrust's default policy each reduction takes a cudaMalloc and a cudaFree,
// and a cudaFree synchronises the whole device; a step makes several
// reductions (bounding box, time-step limits, list drift, h_var's mean,
// the NaN check). Use as thrust::cuda::par(scratch).
#include "DeviceArray.cuh"

#include <cstddef>
#include <map>

namespace sph
{

class ThrustScratch
{
public:
    using value_type = char;

    ThrustScratch() = default;
    ThrustScratch(const ThrustScratch&) = delete;
    ThrustScratch& operator=(const ThrustScratch&) = delete;
    ~ThrustScratch()
    {
        for (auto& [bytes, p] : free_)
        {
            cudaFree(p);
        }
        for (auto& [p, bytes] : used_)
        {
            cudaFree(p);
        }
    }

    // The smallest free block that holds the request, else a new one; a
    // block in use is never handed out twice.
    char* allocate(std::ptrdiff_t request)
    {
        const std::size_t bytes = request > 0 ? static_cast<std::size_t>(request) : 1;
        char* p = nullptr;
        const auto it = free_.lower_bound(bytes);
        std::size_t size = bytes;
        if (it != free_.end())
        {
            size = it->first;
            p = it->second;
            free_.erase(it);
        }
        else
        {
            cudaCheck(cudaMalloc(reinterpret_cast<void**>(&p), size), "allocating thrust's temporary storage");
        }
        used_.emplace(p, size);
        return p;
    }

    void deallocate(char* p, std::size_t)
    {
        const auto it = used_.find(p);
        if (it == used_.end())
        {
            throw FatalError("thrust's temporary storage: a block this scratch did not hand out");
        }
        free_.emplace(it->second, p);
        used_.erase(it);
    }

    // Blocks held, free and in use (tests).
    std::size_t blocks() const { return free_.size() + used_.size(); }

private:
    std::multimap<std::size_t, char*> free_;
    std::map<char*, std::size_t> used_;
};

} // namespace sph
