// CPython 2.7 behaviour that ARIAC 2019's part names depend on. References (CPython 2.7.18):
// Modules/_randommodule.c (init_genrand, init_by_array, genrand_int32, random_random,
// random_seed), Lib/random.py (Random.sample), Objects/stringobject.c (string_hash),
// Objects/dictobject.c (lookdict_string, insertdict, PyDict_SetItem, dictresize, PyDict_Merge).
#include "raekit/orders/py27.hpp"

#include <cmath>
#include <cstdlib>
#include <set>
#include <stdexcept>

namespace raekit::orders::py27 {

// ---- random ---------------------------------------------------------------------------------

namespace {
constexpr int kN = 624;
constexpr int kM = 397;
}  // namespace

Random::Random(std::int64_t seed) {
  // random_seed: n = abs(seed), split into 32-bit words from the least significant; 0 -> [0].
  std::uint64_t n = seed < 0 ? 0 - static_cast<std::uint64_t>(seed) : static_cast<std::uint64_t>(seed);
  std::vector<std::uint32_t> key;
  do {
    key.push_back(static_cast<std::uint32_t>(n & 0xffffffffULL));
    n >>= 32;
  } while (n != 0);
  init_by_array(key);
}

void Random::init_genrand(std::uint32_t s) {
  mt_[0] = s;
  for (int i = 1; i < kN; ++i)
    mt_[i] = 1812433253U * (mt_[i - 1] ^ (mt_[i - 1] >> 30)) + static_cast<std::uint32_t>(i);
  mti_ = kN;
}

void Random::init_by_array(const std::vector<std::uint32_t>& key) {
  init_genrand(19650218U);
  int i = 1;
  std::size_t j = 0;
  for (std::size_t k = std::max<std::size_t>(kN, key.size()); k > 0; --k) {
    mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1664525U)) + key[j] +
             static_cast<std::uint32_t>(j);
    ++i;
    ++j;
    if (i >= kN) {
      mt_[0] = mt_[kN - 1];
      i = 1;
    }
    if (j >= key.size()) j = 0;
  }
  for (int k = kN - 1; k > 0; --k) {
    mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1566083941U)) -
             static_cast<std::uint32_t>(i);
    ++i;
    if (i >= kN) {
      mt_[0] = mt_[kN - 1];
      i = 1;
    }
  }
  mt_[0] = 0x80000000U;  // non-zero initial state
}

std::uint32_t Random::next_u32() {
  static constexpr std::uint32_t mag01[2] = {0x0U, 0x9908b0dfU};
  if (mti_ >= kN) {
    int kk = 0;
    for (; kk < kN - kM; ++kk) {
      const std::uint32_t y = (mt_[kk] & 0x80000000U) | (mt_[kk + 1] & 0x7fffffffU);
      mt_[kk] = mt_[kk + kM] ^ (y >> 1) ^ mag01[y & 1U];
    }
    for (; kk < kN - 1; ++kk) {
      const std::uint32_t y = (mt_[kk] & 0x80000000U) | (mt_[kk + 1] & 0x7fffffffU);
      mt_[kk] = mt_[kk + (kM - kN)] ^ (y >> 1) ^ mag01[y & 1U];
    }
    const std::uint32_t y = (mt_[kN - 1] & 0x80000000U) | (mt_[0] & 0x7fffffffU);
    mt_[kN - 1] = mt_[kM - 1] ^ (y >> 1) ^ mag01[y & 1U];
    mti_ = 0;
  }
  std::uint32_t y = mt_[mti_++];
  y ^= (y >> 11);
  y ^= (y << 7) & 0x9d2c5680U;
  y ^= (y << 15) & 0xefc60000U;
  y ^= (y >> 18);
  return y;
}

double Random::random() {
  const std::uint32_t a = next_u32() >> 5, b = next_u32() >> 6;
  return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
}

std::vector<long> Random::sample_range(long n, long k) {
  if (k < 0 || k > n) throw std::invalid_argument("sample larger than population");
  std::vector<long> result(static_cast<std::size_t>(k));
  // setsize = 21 + 4 ** ceil(log(3k, 4)) for k > 5 (math.log(x, base) = log(x) / log(base)).
  double setsize = 21;
  if (k > 5) setsize += std::pow(4.0, std::ceil(std::log(k * 3.0) / std::log(4.0)));
  if (static_cast<double>(n) <= setsize) {
    std::vector<long> pool(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i) pool[static_cast<std::size_t>(i)] = i;
    for (long i = 0; i < k; ++i) {
      const auto j = static_cast<std::size_t>(random() * static_cast<double>(n - i));
      result[static_cast<std::size_t>(i)] = pool[j];
      pool[j] = pool[static_cast<std::size_t>(n - i - 1)];
    }
  } else {
    std::set<long> selected;
    for (long i = 0; i < k; ++i) {
      auto j = static_cast<long>(random() * static_cast<double>(n));
      while (selected.count(j)) j = static_cast<long>(random() * static_cast<double>(n));
      selected.insert(j);
      result[static_cast<std::size_t>(i)] = j;
    }
  }
  return result;
}

// ---- str hash and dict order ------------------------------------------------------------------

std::int64_t str_hash(std::string_view s) {
  if (s.empty()) return 0;
  // Signed 64-bit arithmetic that wraps, as CPython's `long` does on the platforms ARIAC ran on.
  std::uint64_t x = static_cast<std::uint64_t>(static_cast<unsigned char>(s[0])) << 7;
  for (const char c : s) x = (1000003ULL * x) ^ static_cast<unsigned char>(c);
  x ^= static_cast<std::uint64_t>(s.size());
  auto h = static_cast<std::int64_t>(x);
  return h == -1 ? -2 : h;
}

namespace {
constexpr std::size_t kMinSize = 8;  // PyDict_MINSIZE
constexpr int kPerturbShift = 5;
}  // namespace

Dict::Dict() : table_(kMinSize) {}

std::size_t Dict::lookup(const std::string& key, std::int64_t hash) const {
  const std::size_t mask = table_.size() - 1;
  std::size_t i = static_cast<std::size_t>(hash) & mask;
  auto done = [&](std::size_t slot) {
    const Slot& e = table_[slot];
    return !e.full || (e.hash == hash && e.key == key);
  };
  if (done(i)) return i;
  for (std::size_t perturb = static_cast<std::size_t>(hash);; perturb >>= kPerturbShift) {
    i = (i << 2) + i + perturb + 1;
    if (done(i & mask)) return i & mask;
  }
}

void Dict::insert(const std::string& key, std::int64_t hash) {
  Slot& e = table_[lookup(key, hash)];
  if (e.full) return;  // an existing key keeps its slot
  e.full = true;
  e.hash = hash;
  e.key = key;
  ++used_;
}

void Dict::resize(std::size_t min_used) {
  std::size_t size = kMinSize;
  while (size <= min_used) size <<= 1;
  std::vector<Slot> old(size);
  old.swap(table_);
  used_ = 0;
  for (const Slot& e : old)
    if (e.full) insert(e.key, e.hash);
}

void Dict::set(const std::string& key) {
  const std::size_t before = used_;
  insert(key, str_hash(key));
  // No deletions here, so fill (live + dummy slots) equals used.
  if (used_ > before && used_ * 3 >= table_.size() * 2)
    resize((used_ > 50000 ? 2 : 4) * used_);
}

void Dict::update(const Dict& other) {
  if (other.used_ == 0) return;
  if ((used_ + other.used_) * 3 >= table_.size() * 2) resize((used_ + other.used_) * 2);
  for (const Slot& e : other.table_)
    if (e.full) insert(e.key, e.hash);
}

std::vector<std::string> Dict::keys() const {
  std::vector<std::string> k;
  for (const Slot& e : table_)
    if (e.full) k.push_back(e.key);
  return k;
}

std::vector<std::string> yaml_mapping_order(const std::vector<std::string>& keys) {
  Dict mapping;
  for (const auto& k : keys) mapping.set(k);
  Dict data;
  data.update(mapping);
  return data.keys();
}

}  // namespace raekit::orders::py27
