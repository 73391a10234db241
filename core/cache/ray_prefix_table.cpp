// Allocation of the ray prefix table's runs.
#include "ray_prefix_table.h"

namespace vs {

void RayPrefixTable::reset(std::size_t rays) {
    for (std::size_t i = 0; i < run_count(); ++i) delete runs_[i].load(std::memory_order_relaxed);
    runs_.reset();
    rays_ = rays;
    allocated_.store(0, std::memory_order_relaxed);
    if (rays == 0) return;
    runs_ = std::make_unique<std::atomic<Run*>[]>(run_count());
    for (std::size_t i = 0; i < run_count(); ++i) runs_[i].store(nullptr, std::memory_order_relaxed);
}

void RayPrefixTable::store(std::size_t ray, const RayPrefix& p) {
    std::atomic<Run*>& slot = runs_[ray / kRun];
    Run* run = slot.load(std::memory_order_acquire);
    if (!run) {
        auto fresh = std::make_unique<Run>();  // every entry holds none (chunk 0)
        Run* expected = nullptr;
        if (slot.compare_exchange_strong(expected, fresh.get(), std::memory_order_acq_rel)) {
            run = fresh.release();
            allocated_.fetch_add(1, std::memory_order_relaxed);
        } else {
            run = expected;  // another walk installed it first
        }
    }
    run->prefix[ray % kRun] = p;
}

std::size_t RayPrefixTable::bytes() const {
    return run_count() * sizeof(std::atomic<Run*>) + allocated_.load(std::memory_order_relaxed) * sizeof(Run);
}

std::size_t RayPrefixTable::bytes_at_most(std::size_t rays) {
    const std::size_t runs = (rays + kRun - 1) / kRun;
    return runs * (sizeof(std::atomic<Run*>) + sizeof(Run));
}

}  // namespace vs
