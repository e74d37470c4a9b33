#pragma once
// TileCache: byte-bounded LRU cache of decoded raster tiles, keyed by (level, column, row).

#include <cstddef>
#include <cstdint>
#include <list>
#include <unordered_map>

#include <QImage>

namespace offroad::mapview {

/// A tile of the raster pyramid: level L holds the raster downsampled by 2^L.
struct TileKey {
    int level = 0;
    int tx = 0;
    int ty = 0;

    bool operator==(const TileKey&) const = default;
    std::uint64_t packed() const {
        return (std::uint64_t(std::uint32_t(level)) << 48) |
               (std::uint64_t(std::uint32_t(tx) & 0xFFFFFFU) << 24) |
               (std::uint64_t(std::uint32_t(ty) & 0xFFFFFFU));
    }
};

struct TileKeyHash {
    std::size_t operator()(const TileKey& k) const { return std::hash<std::uint64_t>{}(k.packed()); }
};

class TileCache {
public:
    explicit TileCache(std::size_t max_bytes) : max_bytes_(max_bytes) {}

    /// The tile, marked most recently used; nullptr when absent. Valid until the next insert.
    const QImage* find(const TileKey& key);
    /// The tile without touching the LRU order.
    const QImage* peek(const TileKey& key) const;
    bool contains(const TileKey& key) const { return index_.count(key) != 0; }
    void insert(const TileKey& key, QImage image);
    void remove(const TileKey& key);
    void clear();

    std::size_t bytes() const { return bytes_; }
    std::size_t size() const { return index_.size(); }
    std::size_t maxBytes() const { return max_bytes_; }
    void setMaxBytes(std::size_t max_bytes);

private:
    struct Entry {
        TileKey key;
        QImage image;
    };
    void evict();

    std::size_t max_bytes_;
    std::size_t bytes_ = 0;
    std::list<Entry> lru_;  ///< front = most recently used
    std::unordered_map<TileKey, std::list<Entry>::iterator, TileKeyHash> index_;
};

}  // namespace offroad::mapview
