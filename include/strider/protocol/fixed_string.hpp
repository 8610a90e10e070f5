#pragma once
// FixedString<N>: a string of at most N chars in an inline buffer (no heap). Used for team
// names, say/hear messages and rsg paths in the protocol structs, which must not allocate.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace strider::protocol {

template <std::size_t N>
class FixedString {
 public:
  static constexpr std::size_t kCapacity = N;

  constexpr FixedString() = default;

  // Copies text in; returns false (and stores the first N chars) if text is longer than N.
  constexpr bool assign(std::string_view text) {
    const std::size_t n = std::min(text.size(), N);
    std::copy_n(text.data(), n, data_.begin());
    size_ = n;
    return n == text.size();
  }

  constexpr void clear() { size_ = 0; }
  constexpr std::string_view view() const { return {data_.data(), size_}; }
  constexpr std::size_t size() const { return size_; }
  constexpr bool empty() const { return size_ == 0; }

  friend constexpr bool operator==(const FixedString& a, const FixedString& b) {
    return a.view() == b.view();
  }
  friend constexpr bool operator==(const FixedString& a, std::string_view b) { return a.view() == b; }

 private:
  std::array<char, N> data_{};
  std::size_t size_ = 0;
};

}  // namespace strider::protocol
