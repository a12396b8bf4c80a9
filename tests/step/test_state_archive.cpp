// The state as bytes: one field list saves and restores a struct; values come back bit for bit
// (negative zero, NaN payloads, denormals); a state cut short or with a damaged length is refused.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>

#include "step/state_archive.hpp"

using namespace gsdem;

namespace {
struct Inner {
  int count = 0;
  std::string name;
  template <class Archive>
  void archive(Archive& a) {
    a(count, name);
  }
};
struct Outer {
  double x = 0;
  long step = 0;
  bool flag = false;
  std::vector<double> values;
  std::vector<std::pair<double, std::string>> entries;
  std::vector<Inner> inner;
  std::vector<std::string> words;
  template <class Archive>
  void archive(Archive& a) {
    a(x, step, flag, values, entries, inner, words);
  }
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

TEST_CASE("a struct saved and restored by its field list comes back bit for bit", "[state_archive]") {
  Outer o;
  o.x = -0.0;
  o.step = 123456789012L;
  o.flag = true;
  o.values = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::denorm_min(), 1.0 / 3.0, -1e300};
  o.entries = {{0.01, "particles/particles_000001.vtp"}, {0.02, ""}};
  o.inner = {{3, "fill"}, {-1, std::string("a\0b", 3)}};
  o.words = {"target pressure", "settled"};
  StateWriter w;
  w(o);
  Outer r;
  StateReader reader(w.bytes().data(), w.bytes().size());
  reader(r);
  CHECK(reader.at_end());
  CHECK(same_bits(r.x, -0.0));
  CHECK(r.step == o.step);
  CHECK(r.flag);
  REQUIRE(r.values.size() == 4);
  for (int k = 0; k < 4; ++k) CHECK(same_bits(r.values[k], o.values[k]));
  CHECK(r.entries == o.entries);
  REQUIRE(r.inner.size() == 2);
  CHECK(r.inner[1].count == -1);
  CHECK(r.inner[1].name == std::string("a\0b", 3));
  CHECK(r.words == o.words);
  // What the bytes are: the plain fields as they are, each vector and string after its length.
  CHECK(w.bytes().size() == 8 + 8 + 1 + (8 + 4 * 8) + (8 + 2 * (8 + 8) + 30) + (8 + 2 * (4 + 8) + 4 + 3) +
                                (8 + 8 + 15 + 8 + 7));
}

TEST_CASE("a state cut short, or with a length longer than itself, is refused", "[state_archive]") {
  Outer o;
  o.values.assign(100, 1.5);
  StateWriter w;
  w(o);
  const std::string& bytes = w.bytes();
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, bytes.size() / 2, bytes.size() - 1}) {
    INFO("cut to " << cut << " of " << bytes.size() << " bytes");
    StateReader reader(bytes.data(), cut);
    Outer r;
    CHECK_THROWS_AS(reader(r), StateReadError);
  }
  // The vector's length (after x, step, flag) made huge: refused before anything is allocated.
  std::string damaged = bytes;
  const std::uint64_t huge = std::uint64_t{1} << 60;
  std::memcpy(&damaged[17], &huge, sizeof huge);
  StateReader reader(damaged.data(), damaged.size());
  Outer r;
  CHECK_THROWS_WITH(reader(r), Catch::Contains("longer than itself"));
}
