// A FIFO of trivially copyable items in one circular buffer: a FIFO channel's tokens and
// values. A push or pop is a copy or two (where the buffer wraps) and no allocation; the
// buffer doubles when full, so it settles at the channel's maximal occupancy after a few
// tokens. Its storage is left uninitialised (new T[]): pages are touched only as items
// arrive, never zero-filled first (first touch is what costs on this VM).
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <type_traits>
#include <vector>

namespace hls4pc::systemc {

template <class T>
class Ring {
    static_assert(std::is_trivially_copyable_v<T>, "items are moved with plain copies");

public:
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    const T& front() const { return buf_[head_]; }

    void push_back(const T& v) { push_back(&v, 1); }
    void push_back(const T* items, std::size_t n) {
        if (n == 0) return;
        if (size_ + n > cap_) grow(size_ + n);
        const std::size_t tail = (head_ + size_) & (cap_ - 1), first = std::min(n, cap_ - tail);
        std::copy_n(items, first, buf_.get() + tail);
        std::copy_n(items + first, n - first, buf_.get());
        size_ += n;
    }
    // Removes the n oldest items (n <= size()), appended to *out unless out is nullptr.
    void pop_front(std::size_t n, std::vector<T>* out) {
        if (n == 0) return;
        if (out) {
            const std::size_t first = std::min(n, cap_ - head_);
            out->insert(out->end(), buf_.get() + head_, buf_.get() + head_ + first);
            out->insert(out->end(), buf_.get(), buf_.get() + (n - first));
        }
        head_ = (head_ + n) & (cap_ - 1);
        size_ -= n;
    }

private:
    // Capacity a power of two, so that positions wrap with a mask.
    void grow(std::size_t needed) {
        std::size_t cap = cap_ ? cap_ * 2 : 16;
        while (cap < needed) cap *= 2;
        std::unique_ptr<T[]> b(new T[cap]);
        const std::size_t first = std::min(size_, cap_ - head_);
        std::copy_n(buf_.get() + head_, first, b.get());
        std::copy_n(buf_.get(), size_ - first, b.get() + first);
        buf_ = std::move(b);
        cap_ = cap;
        head_ = 0;
    }
    std::unique_ptr<T[]> buf_;
    std::size_t cap_ = 0, head_ = 0, size_ = 0;
};

}  // namespace hls4pc::systemc
