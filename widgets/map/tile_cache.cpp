// TileCache implementation.

#include "map/tile_cache.hpp"

namespace offroad::mapview {

namespace {
std::size_t image_bytes(const QImage& image) { return std::size_t(image.sizeInBytes()); }
}  // namespace

const QImage* TileCache::find(const TileKey& key) {
    const auto it = index_.find(key);
    if (it == index_.end()) return nullptr;
    lru_.splice(lru_.begin(), lru_, it->second);
    return &it->second->image;
}

const QImage* TileCache::peek(const TileKey& key) const {
    const auto it = index_.find(key);
    return it == index_.end() ? nullptr : &it->second->image;
}

void TileCache::insert(const TileKey& key, QImage image) {
    remove(key);
    bytes_ += image_bytes(image);
    lru_.push_front(Entry{key, std::move(image)});
    index_.emplace(key, lru_.begin());
    evict();
}

void TileCache::remove(const TileKey& key) {
    const auto it = index_.find(key);
    if (it == index_.end()) return;
    bytes_ -= image_bytes(it->second->image);
    lru_.erase(it->second);
    index_.erase(it);
}

void TileCache::clear() {
    lru_.clear();
    index_.clear();
    bytes_ = 0;
}

void TileCache::setMaxBytes(std::size_t max_bytes) {
    max_bytes_ = max_bytes;
    evict();
}

void TileCache::evict() {
    // Keep at least the newest tile, however large.
    while (bytes_ > max_bytes_ && lru_.size() > 1) {
        const Entry& last = lru_.back();
        bytes_ -= image_bytes(last.image);
        index_.erase(last.key);
        lru_.pop_back();
    }
}

}  // namespace offroad::mapview
