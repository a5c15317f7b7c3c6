// SimRip — appending and reading plain values as bytes, for the codecs.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace simrip {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}

  template <typename T>
    requires std::is_trivially_copyable_v<T>
  void Put(const T& value) {
    Append(&value, sizeof(T));
  }
  void PutString(const std::string& text) {
    Put(static_cast<std::uint32_t>(text.size()));
    Append(text.data(), text.size());
  }

 private:
  void Append(const void* data, std::size_t size) {
    const std::size_t old_size = out_.size();
    out_.resize(old_size + size);
    if (size > 0) std::memcpy(out_.data() + old_size, data, size);
  }

  std::vector<std::uint8_t>& out_;
};

//! Reads what ByteWriter wrote; any read past the end sets failed() and yields zeros.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> in) : in_(in) {}

  template <typename T>
    requires std::is_trivially_copyable_v<T>
  T Get() {
    T value{};
    if (!Take(sizeof(T))) return value;
    std::memcpy(&value, in_.data() + pos_ - sizeof(T), sizeof(T));
    return value;
  }
  std::string GetString() {
    const auto size = Get<std::uint32_t>();
    if (!Take(size)) return {};
    return std::string(reinterpret_cast<const char*>(in_.data() + pos_ - size), size);
  }
  //! A count that must fit in what is left, each element taking at least `min_element_size`.
  std::uint32_t GetCount(std::size_t min_element_size) {
    const auto count = Get<std::uint32_t>();
    if (count * min_element_size > in_.size() - pos_) failed_ = true;
    return failed_ ? 0 : count;
  }

  bool failed() const { return failed_; }
  bool at_end() const { return pos_ == in_.size(); }

 private:
  bool Take(std::size_t size) {
    if (failed_ || size > in_.size() - pos_) {
      failed_ = true;
      return false;
    }
    pos_ += size;
    return true;
  }

  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

}  // namespace simrip
