// graph/digest.hpp and bytes.hpp: XXH3 digests against the reference test
// vectors, size-prefixed fields, and the bounds-checked byte reader.
#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "pcflow/graph/bytes.hpp"
#include "pcflow/graph/digest.hpp"

using namespace pcflow;

TEST_CASE("digest: XXH3-128 and XXH3-64 match the reference values", "[graph]") {
  // xxHash's published values: XXH3_128bits("") and ("abc"), canonical
  // big-endian form as `xxhsum -H2` prints it; XXH3_64bits likewise
  CHECK(digestOf("", 0).hex() == "99aa06d3014798d86001c324468d497f");
  CHECK(digestOf("abc", 3).hex() == "06b05ab6733a618578af5f94892f3950");
  CHECK(checksum64("", 0) == 0x2d06800538d394c2ULL);
  CHECK(checksum64("abc", 3) == 0x78af5f94892f3950ULL);
  // a fresh hasher is the digest of nothing; fed in pieces, of the concatenation
  CHECK(Hasher().finish() == digestOf("", 0));
  Hasher pieces;
  pieces.raw("a", 1).raw("bc", 2);
  CHECK(pieces.finish() == digestOf("abc", 3));
  // finish() does not end the stream
  pieces.raw("d", 1);
  CHECK(pieces.finish() == digestOf("abcd", 4));
}

TEST_CASE("digest: sized fields never collide by concatenation", "[graph]") {
  Hasher ab_c, a_bc;
  ab_c.text("ab").text("c");
  a_bc.text("a").text("bc");
  CHECK(ab_c.finish() != a_bc.finish());
  Hasher empty, none;
  empty.text("");
  CHECK(empty.finish() != none.finish());  // an empty field still counts

  // text() is bytes() is u64(size) + raw()
  Hasher text, bytes, spelled;
  text.text("xyz");
  bytes.bytes("xyz", 3);
  spelled.u64(3).raw("xyz", 3);
  CHECK(text.finish() == bytes.finish());
  CHECK(text.finish() == spelled.finish());

  const std::vector<double> values = {1.5, -2.0};
  Hasher array, raw;
  array.array(std::span<const double>(values));
  raw.bytes(values.data(), values.size() * sizeof(double));
  CHECK(array.finish() == raw.finish());

  const Digest inner = digestOf("abc", 3);
  Hasher nested, flat;
  nested.digest(inner);
  flat.raw(inner.bytes.data(), 16);
  CHECK(nested.finish() == flat.finish());
}

TEST_CASE("digest: hex text round-trips and rejects anything else", "[graph]") {
  const Digest digest = digestOf("abc", 3);
  const std::string hex = digest.hex();
  CHECK(hex.size() == 32);
  CHECK(hex.find_first_not_of("0123456789abcdef") == std::string::npos);
  CHECK(Digest::fromHex(hex) == digest);
  CHECK_THROWS_AS(Digest::fromHex(hex.substr(1)), std::invalid_argument);
  CHECK_THROWS_AS(Digest::fromHex(hex + "0"), std::invalid_argument);
  CHECK_THROWS_WITH(Digest::fromHex(std::string(31, '0') + "g"), Catch::Contains("not a digest"));
  CHECK_THROWS_AS(Digest::fromHex(""), std::invalid_argument);
  // ordered, so digests can key maps
  CHECK((Digest{} < digest) != (digest < Digest{}));
  CHECK(Digest{}.hex() == std::string(32, '0'));
}

TEST_CASE("bytes: what ByteWriter writes ByteReader reads back", "[graph]") {
  ByteWriter out;
  out.put<std::uint8_t>(7);
  out.put<double>(-0.25);
  out.put(Vec3(1, 2, 3));
  out.text("name");
  out.text("");
  const std::vector<std::int32_t> numbers = {1, -2, 3};
  out.array(std::span<const std::int32_t>(numbers));
  out.array(std::span<const double>());
  CHECK(out.bytes().size() == 1 + 8 + 24 + (8 + 4) + 8 + (8 + 12) + 8);

  ByteReader in(out.bytes());
  CHECK(in.get<std::uint8_t>() == 7);
  CHECK(in.get<double>() == -0.25);
  CHECK(in.get<Vec3>() == Vec3(1, 2, 3));
  CHECK(in.text() == "name");
  CHECK(in.text().empty());
  CHECK(in.array<std::int32_t>() == numbers);
  CHECK(in.array<double>().empty());
  CHECK(in.atEnd());
  CHECK_NOTHROW(in.expectEnd());
}

TEST_CASE("bytes: reading past the end or a count beyond the data throws CorruptData", "[graph]") {
  ByteWriter out;
  out.put<std::uint32_t>(5);
  ByteReader shortRead(out.bytes());
  CHECK_THROWS_WITH(shortRead.get<std::uint64_t>(), "serialized data is truncated");

  // counts say more than the bytes hold: refused before any allocation
  for (std::uint64_t count : {std::uint64_t{2}, std::uint64_t{1} << 40, std::numeric_limits<std::uint64_t>::max()}) {
    ByteWriter claim;
    claim.put<std::uint64_t>(count);
    claim.put<double>(1.0);  // room for one double only
    ByteReader doubles(claim.bytes());
    CHECK_THROWS_WITH(doubles.array<double>(), "serialized count exceeds the data");
    ByteReader text(claim.bytes());
    if (count > 8) CHECK_THROWS_AS(text.text(), CorruptData);
  }
  // trailing bytes
  ByteWriter extra;
  extra.put<std::uint8_t>(1);
  extra.put<std::uint8_t>(2);
  ByteReader trailing(extra.bytes());
  trailing.get<std::uint8_t>();
  CHECK_FALSE(trailing.atEnd());
  CHECK_THROWS_WITH(trailing.expectEnd(), "trailing bytes after the serialized value");
}
