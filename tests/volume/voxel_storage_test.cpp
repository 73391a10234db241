// Voxels at their own width: storage kinds, element access, and a Volume's statistics per type.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "core/volume/volume.h"

namespace vs {
namespace {

// A deterministic 5x4x3 pattern spanning most of T's range.
template <class T>
std::vector<T> pattern() {
    std::vector<T> v(60);
    const bool is_float = std::is_floating_point_v<T>;
    const double lo = is_float ? -1000.5 : double(std::numeric_limits<T>::lowest());
    const double hi = is_float ? 2000.25 : double(std::numeric_limits<T>::max());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = T(lo + (hi - lo) * double((i * 37) % 60) / 59.0);
    return v;
}

template <class T>
VoxelStorage owned_copy(const std::vector<T>& v) {
    VoxelStorage s = VoxelStorage::allocate(storage_type_of<T>(), v.size());
    std::copy(v.begin(), v.end(), s.mutable_as<T>());
    return s;
}

template <class T>
void expect_same_statistics_as_float() {
    const std::vector<T> data = pattern<T>();
    const Volume typed(5, 4, 3, glm::dvec3(1.0), owned_copy(data), ScalarType::u16, "typed");
    const Volume floats(5, 4, 3, glm::dvec3(1.0), std::vector<float>(data.begin(), data.end()), ScalarType::u16, "float");
    EXPECT_EQ(typed.voxels().type(), storage_type_of<T>());
    EXPECT_EQ(typed.voxels().bytes(), data.size() * sizeof(T));
    EXPECT_EQ(typed.range(), floats.range());
    EXPECT_EQ(typed.histogram(256), floats.histogram(256));
    EXPECT_EQ(typed.histogram(7), floats.histogram(7));
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 5; ++i) ASSERT_EQ(typed.at(i, j, k), floats.at(i, j, k));
    EXPECT_EQ(typed.voxels().to_floats(), floats.voxels().to_floats());
}

TEST(VoxelStorage, EveryTypeGivesTheFloatVolumesRangeHistogramAndValues) {
    expect_same_statistics_as_float<std::uint8_t>();
    expect_same_statistics_as_float<std::int8_t>();
    expect_same_statistics_as_float<std::uint16_t>();
    expect_same_statistics_as_float<std::int16_t>();
    expect_same_statistics_as_float<float>();
}

TEST(VoxelStorage, StorageTypesFollowTheSourceType) {
    EXPECT_EQ(storage_type_for(ScalarType::u8), StorageType::u8);
    EXPECT_EQ(storage_type_for(ScalarType::i16), StorageType::i16);
    EXPECT_EQ(storage_type_for(ScalarType::u32), StorageType::f32);
    EXPECT_EQ(storage_type_for(ScalarType::i32), StorageType::f32);
    EXPECT_EQ(storage_type_for(ScalarType::f64), StorageType::f32);
    EXPECT_EQ(storage_type_size(StorageType::u16), 2u);
}

TEST(VoxelStorage, BorrowedMemoryIsReadOnlyAndKeptAliveByItsOwner) {
    auto block = std::make_shared<std::vector<std::uint16_t>>(std::vector<std::uint16_t>{1, 2, 3, 4, 5, 6, 7, 8});
    std::weak_ptr<std::vector<std::uint16_t>> watch = block;
    VoxelStorage s = VoxelStorage::borrowed(StorageType::u16, block->data(), block->size(), block);
    block.reset();
    ASSERT_FALSE(watch.expired());
    EXPECT_TRUE(s.is_borrowed());
    EXPECT_THROW(s.mutable_data(), std::logic_error);
    EXPECT_THROW(s.as<float>(), std::logic_error);
    EXPECT_EQ(s.at(6), 7.0f);
    {
        const Volume v(2, 2, 2, glm::dvec3(1.0), s, ScalarType::u16, "mapped");
        EXPECT_EQ(v.range(), (ValueRange{1.0f, 8.0f}));
    }
    s = VoxelStorage();
    EXPECT_TRUE(watch.expired());
}

TEST(VoxelStorage, NonFiniteFloatsAreReplacedWhenOwnedAndRefusedWhenBorrowed) {
    std::vector<float> data = {1.0f, std::nanf(""), 3.0f, std::numeric_limits<float>::infinity()};
    const Volume owned(4, 1, 1, glm::dvec3(1.0), data, ScalarType::f32, "owned");
    EXPECT_EQ(owned.non_finite_count(), 2u);
    EXPECT_EQ(owned.at(1, 0, 0), 1.0f);
    EXPECT_EQ(owned.at(3, 0, 0), 1.0f);
    auto block = std::make_shared<std::vector<float>>(data);
    try {
        Volume(4, 1, 1, glm::dvec3(1.0), VoxelStorage::borrowed(StorageType::f32, block->data(), 4, block),
               ScalarType::f32, "mapped");
        FAIL() << "borrowed non-finite floats were accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("2 NaN or infinite"), std::string::npos) << e.what();
    }
}

TEST(VoxelStorage, AStorageOfTheWrongCountIsRefused) {
    EXPECT_THROW(Volume(2, 2, 2, glm::dvec3(1.0), VoxelStorage::allocate(StorageType::u8, 7), ScalarType::u8, "short"),
                 std::invalid_argument);
}

}  // namespace
}  // namespace vs
