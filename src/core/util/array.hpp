// st::Array<T>: the genome's per-level arrays. A std::vector that can also
// be a read-only view of bytes someone else keeps alive (a memory-mapped
// native file), so that loading a 600 MB genome maps its sections instead of
// copying them into fresh pages. Reading a view costs nothing extra; the
// first change to a viewed array copies it into owned memory (copy on
// write), so every writer keeps working unchanged. Header-only, no I/O;
// C++17 too (the template reader's gemmi needs it).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <initializer_list>
#include <memory>
#if __cplusplus >= 202002L
#include <span>
#endif
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace st {

namespace detail {
// Views turned into owned copies since the start (tests check that drawing a
// mapped genome never copies it).
inline std::atomic<uint64_t>& array_view_copies() {
    static std::atomic<uint64_t> n{0};
    return n;
}
}  // namespace detail

template <class T>
class Array {
public:
    using value_type = T;
    using size_type = size_t;
    using iterator = T*;
    using const_iterator = const T*;
    using reference = T&;
    using const_reference = const T&;

    Array() = default;
    Array(std::vector<T> v) : own_(std::move(v)) {}  // NOLINT: a vector is an owned array
    Array(std::initializer_list<T> l) : own_(l) {}
    explicit Array(size_t n, const T& v = T()) : own_(n, v) {}
    template <class It, std::enable_if_t<!std::is_integral_v<It>, int> = 0>
    Array(It first, It last) : own_(first, last) {}

    // A view of n elements at p; `keep` holds what keeps p valid.
    static Array view(const T* p, size_t n, std::shared_ptr<const void> keep) {
        Array a;
        a.view_ = p;
        a.view_size_ = n;
        a.keep_ = std::move(keep);
        return a;
    }
    bool is_view() const { return keep_ != nullptr; }

    size_t size() const { return is_view() ? view_size_ : own_.size(); }
    bool empty() const { return size() == 0; }
    const T* data() const { return is_view() ? view_ : own_.data(); }
    const T& operator[](size_t i) const { return data()[i]; }
    const T& at(size_t i) const {
        if (i >= size()) throw std::out_of_range("st::Array::at");
        return data()[i];
    }
    const T* begin() const { return data(); }
    const T* end() const { return data() + size(); }
    const T* cbegin() const { return begin(); }
    const T* cend() const { return end(); }
    const T& front() const { return data()[0]; }
    const T& back() const { return data()[size() - 1]; }
#if __cplusplus >= 202002L
    std::span<const T> span() const { return {data(), size()}; }
    operator std::span<const T>() const { return span(); }  // NOLINT
#endif
    std::vector<T> to_vector() const { return {begin(), end()}; }
    // Bytes this array holds in memory (a view: the mapped bytes).
    size_t bytes() const { return (is_view() ? view_size_ : own_.capacity()) * sizeof(T); }

    // Everything below changes the array: a view is copied first.
    T* data() { return owned().data(); }
    T& operator[](size_t i) { return owned()[i]; }
    T* begin() { return owned().data(); }
    T* end() { return owned().data() + own_.size(); }
    T& front() { return owned().front(); }
    T& back() { return owned().back(); }
    void push_back(const T& v) { owned().push_back(v); }
    template <class... A>
    T& emplace_back(A&&... a) { return owned().emplace_back(std::forward<A>(a)...); }
    void pop_back() { owned().pop_back(); }
    void resize(size_t n) { owned().resize(n); }
    void resize(size_t n, const T& v) { owned().resize(n, v); }
    void reserve(size_t n) { owned().reserve(n); }
    void assign(size_t n, const T& v) { drop_view(); own_.assign(n, v); }
    template <class It, std::enable_if_t<!std::is_integral_v<It>, int> = 0>
    void assign(It first, It last) {
        std::vector<T> v(first, last);  // first may point into this array
        drop_view();
        own_ = std::move(v);
    }
    void clear() { drop_view(); own_.clear(); }
    void shrink_to_fit() { if (!is_view()) own_.shrink_to_fit(); }
    // The owned vector (a view is copied first), for code that needs one.
    std::vector<T>& vector() { return owned(); }

    friend bool operator==(const Array& a, const Array& b) {
        return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
    }
    friend bool operator==(const Array& a, const std::vector<T>& b) {
        return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
    }

private:
    std::vector<T>& owned() {
        if (is_view()) {
            ++detail::array_view_copies();
            own_.assign(view_, view_ + view_size_);
            drop_view();
        }
        return own_;
    }
    void drop_view() {
        view_ = nullptr;
        view_size_ = 0;
        keep_.reset();
    }

    std::vector<T> own_;
    const T* view_ = nullptr;
    size_t view_size_ = 0;
    std::shared_ptr<const void> keep_;
};

}  // namespace st
