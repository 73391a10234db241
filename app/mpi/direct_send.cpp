// Direct send: one all-to-all of strips, a front-to-back composite per strip, one gather.
#include "direct_send.h"

#include <stdexcept>

#include "core/parallel/partial_images.h"

namespace vs {
namespace {

// Colour and transmittance of a pixel, as sent.
constexpr int kFloatsPerPixel = 4;

std::size_t pixels_of(const Rect& r) { return r.empty() ? 0 : std::size_t(r.width()) * std::size_t(r.height()); }

void pack(const Image& image, const Rect& r, std::vector<float>& out) {
    for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(image.width) + std::size_t(x);
            const glm::vec3& c = image.pixels[i];
            out.insert(out.end(), {c.x, c.y, c.z, image.transmittance[i]});
        }
}

// A packed block of width x height pixels as a partial image of its own.
Image unpack(const float* block, int width, int height) {
    Image image = empty_partial(width, height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        image.pixels[i] = {block[i * 4], block[i * 4 + 1], block[i * 4 + 2]};
        image.transmittance[i] = block[i * 4 + 3];
    }
    return image;
}

int count_of(const Rect& r) { return int(pixels_of(r) * kFloatsPerPixel); }

}  // namespace

Rect composite_strip(const Rect& rect, int r, int ranks) {
    const long long h = rect.empty() ? 0 : rect.height();
    return {rect.x0, rect.y0 + int(h * r / ranks), rect.x1, rect.y0 + int(h * (r + 1) / ranks)};
}

std::size_t direct_send(const Image& partial, const Rect& rect, const std::vector<int>& order, MPI_Comm comm,
                        Image* composite, const StripObserver& before_part) {
    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    if (!partial.partial() || int(order.size()) != size)
        throw std::invalid_argument("direct_send: a partial image and one part per rank are needed");
    const Rect clipped{std::max(rect.x0, 0), std::max(rect.y0, 0), std::min(rect.x1, partial.width),
                       std::min(rect.y1, partial.height)};
    if (clipped.empty()) return 0;
    const std::size_t ranks = static_cast<std::size_t>(size);

    // Every rank's strip of my image, in rank order.
    std::vector<float> send;
    std::vector<int> send_counts(ranks), send_offsets(ranks);
    std::size_t bytes_sent = 0;
    for (int r = 0; r < size; ++r) {
        const Rect strip = composite_strip(clipped, r, size);
        send_offsets[std::size_t(r)] = int(send.size());
        pack(partial, strip, send);
        send_counts[std::size_t(r)] = count_of(strip);
        if (r != rank) bytes_sent += std::size_t(count_of(strip)) * sizeof(float);
    }
    // My strip from every rank.
    const Rect mine = composite_strip(clipped, rank, size);
    std::vector<float> received(std::size_t(count_of(mine)) * ranks);
    std::vector<int> receive_counts(ranks, count_of(mine)), receive_offsets(ranks);
    for (int r = 0; r < size; ++r) receive_offsets[std::size_t(r)] = r * count_of(mine);
    MPI_Alltoallv(send.data(), send_counts.data(), send_offsets.data(), MPI_FLOAT, received.data(),
                  receive_counts.data(), receive_offsets.data(), MPI_FLOAT, comm);

    // Front to back over my strip.
    Image strip = empty_partial(mine.width(), std::max(mine.height(), 0));
    if (!mine.empty())
        for (int part : order) {
            if (before_part) before_part(part, strip, mine);
            composite_behind(strip, unpack(received.data() + receive_offsets[std::size_t(part)], strip.width, strip.height));
        }

    // Rank 0 gathers every strip.
    std::vector<float> mine_packed;
    if (!mine.empty()) pack(strip, Rect{0, 0, strip.width, strip.height}, mine_packed);
    std::vector<int> gather_counts(ranks), gather_offsets(ranks);
    int total = 0;
    for (int r = 0; r < size; ++r) {
        gather_offsets[std::size_t(r)] = total;
        gather_counts[std::size_t(r)] = count_of(composite_strip(clipped, r, size));
        total += gather_counts[std::size_t(r)];
    }
    std::vector<float> gathered(rank == 0 ? std::size_t(total) : 0);
    MPI_Gatherv(mine_packed.data(), int(mine_packed.size()), MPI_FLOAT, gathered.data(), gather_counts.data(),
                gather_offsets.data(), MPI_FLOAT, 0, comm);
    if (rank != 0) return bytes_sent + mine_packed.size() * sizeof(float);
    if (!composite || composite->width != partial.width || composite->height != partial.height || !composite->partial())
        throw std::invalid_argument("direct_send: rank 0 needs a partial image of the frame's size to gather into");
    for (int r = 0; r < size; ++r) {
        const Rect s = composite_strip(clipped, r, size);
        const float* block = gathered.data() + gather_offsets[std::size_t(r)];
        for (int y = s.y0; y < s.y1; ++y)
            for (int x = s.x0; x < s.x1; ++x, block += kFloatsPerPixel) {
                const std::size_t i = std::size_t(y) * std::size_t(composite->width) + std::size_t(x);
                composite->pixels[i] = {block[0], block[1], block[2]};
                composite->transmittance[i] = block[3];
            }
    }
    return bytes_sent;
}

}  // namespace vs
