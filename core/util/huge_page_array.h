// A large uninitialised array placed on transparent huge pages where the kernel allows it.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <type_traits>

#include "core/util/huge_pages.h"

namespace vs {

// The renderer's big arrays (the sample cache's directory and the gradient volume) are read
// along rays that jump between distant pages; with 4 KB pages nearly every ray start is a TLB
// miss and a fill faults in one page per 4 KB. 2 MB pages (allocate_on_huge_pages) make both
// rare. Elements are left uninitialised: every one is written before it is read, and zeroing
// hundreds of MB first would only cost time.
template <class T>
class HugePageArray {
    static_assert(std::is_trivially_default_constructible_v<T> && std::is_trivially_destructible_v<T>,
                  "elements are neither constructed nor destroyed");

public:
    HugePageArray() = default;
    explicit HugePageArray(std::size_t n) { reset(n); }

    // Keeps the old block when it is big enough and not wastefully so: a re-fill after a camera
    // move then writes into pages already mapped instead of faulting in hundreds of MB again.
    void reset(std::size_t n) {
        if (n > capacity_ || n < capacity_ / 2) {
            data_.reset(n ? allocate(n) : nullptr);
            capacity_ = n;
        }
        size_ = n;
    }
    T& operator[](std::size_t i) { return data_.get()[i]; }
    const T& operator[](std::size_t i) const { return data_.get()[i]; }
    T* data() { return data_.get(); }
    const T* data() const { return data_.get(); }
    std::size_t size() const { return size_; }

private:
    static T* allocate(std::size_t n) { return static_cast<T*>(allocate_on_huge_pages(n * sizeof(T))); }
    struct Free {
        void operator()(T* p) const { std::free(p); }
    };
    std::unique_ptr<T, Free> data_;
    std::size_t size_ = 0, capacity_ = 0;
};

}  // namespace vs
