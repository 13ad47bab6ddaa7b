#pragma once
/// Just enough of CPython 2.7 to name parts as ARIAC 2019's gear.py does (orders/ariac_names.hpp):
/// its random stream (`random.seed(int)`, `random.random()`, `random.sample`) and the iteration
/// order of a dict of str keys built by PyYAML. Hand-rolled: no library reproduces CPython 2.7's
/// exact sequences, and running Python 2.7 is not an option on Debian bookworm.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace raekit::orders::py27 {

/// CPython 2.7's random.Random: MT19937 seeded by init_by_array from |seed| split into 32-bit
/// words (Modules/_randommodule.c, random_seed), random() from two draws (53 bits).
class Random {
 public:
  explicit Random(std::int64_t seed);
  /// random.random(): [0, 1) with 53 random bits.
  [[nodiscard]] double random();
  /// random.sample(range(n), k) (Lib/random.py, 2.7): the pool branch when n is at most the
  /// set-size bound, else the set branch; both reproduced.
  [[nodiscard]] std::vector<long> sample_range(long n, long k);
  /// One raw 32-bit output (genrand_int32).
  [[nodiscard]] std::uint32_t next_u32();

 private:
  void init_genrand(std::uint32_t s);
  void init_by_array(const std::vector<std::uint32_t>& key);
  std::array<std::uint32_t, 624> mt_{};
  int mti_ = 625;
};

/// hash(str) of a 64-bit CPython 2.7 without hash randomisation (its default).
[[nodiscard]] std::int64_t str_hash(std::string_view s);

/// A CPython 2.7 dict of str keys, reduced to what decides iteration order: open addressing with
/// perturbation, resizing on fill, and dict.update's one presize (Objects/dictobject.c).
class Dict {
 public:
  Dict();
  /// d[key] = value: a new key takes the first free slot of its probe sequence; an existing key
  /// keeps its slot. May resize (to the smallest power of 2 above 4 x used), re-inserting in slot
  /// order.
  void set(const std::string& key);
  /// d.update(other) for another dict: one resize up front when needed, then other's keys in
  /// other's slot order, with no further resize.
  void update(const Dict& other);
  /// Keys in iteration order (slot order).
  [[nodiscard]] std::vector<std::string> keys() const;
  [[nodiscard]] std::size_t size() const { return used_; }

 private:
  struct Slot {
    bool full = false;
    std::int64_t hash = 0;
    std::string key;
  };
  /// The slot `key` occupies, or the free slot where it goes.
  std::size_t lookup(const std::string& key, std::int64_t hash) const;
  void insert(const std::string& key, std::int64_t hash);
  void resize(std::size_t min_used);
  std::vector<Slot> table_;
  std::size_t used_ = 0;
};

/// The iteration order of the dict PyYAML (Python 2) builds for a mapping with these keys in file
/// order: construct_mapping fills a dict key by key, construct_yaml_map copies it with update().
/// Repeated keys keep their first position.
[[nodiscard]] std::vector<std::string> yaml_mapping_order(const std::vector<std::string>& keys);

}  // namespace raekit::orders::py27
