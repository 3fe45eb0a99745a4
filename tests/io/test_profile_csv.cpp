// The profile CSV reader (io/profile_csv.h): bad rows refused at their line, and streaming.
// `amrtwin inverse` streams its profile CSV: a file larger than the bound on files read whole
// (32 MiB) is read a line at a time, every sample handed on as it is read, none held. Long rows
// (72 bytes: digits a CSV writer may well give) keep the row count, and the time, down: about 2 s
// on a loaded machine for 34 MiB written and parsed.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>

#include "common/input_error.h"
#include "common/input_limits.h"
#include "io/profile_csv.h"
#include "temp_dir.h"

using namespace amr;

TEST_CASE("profile CSV: a file over 32 MiB streams through, every sample in order") {
  test::TempDir dir("stream");
  const std::string path = dir.path("long.csv");
  const long n = 500'000;  // rows of 72-73 bytes: 34 MiB
  {
    std::ofstream out(path);
    out << "t,v,w\n";
    char line[128];
    for (long k = 0; k < n; ++k) {
      std::snprintf(line, sizeof line, "%.17f,0.2500000000000000000000,-0.5000000000000000000000\n",
                    0.001 * static_cast<double>(k) + 10.0);
      out << line;
    }
  }
  REQUIRE(std::ifstream(path, std::ios::ate).tellg() >
          static_cast<long>(limits::kMaxInputFileBytes));
  long seen = 0;
  double last_t = -1;
  bool ordered = true, values = true;
  const long rows = streamProfileCsv(path, [&](double t, double v, double w) {
    ordered = ordered && t > last_t;
    values = values && v == 0.25 && w == -0.5;
    last_t = t;
    ++seen;
  });
  CHECK(rows == n);
  CHECK(seen == n);
  CHECK(ordered);
  CHECK(values);
  CHECK(last_t == Approx(0.001 * static_cast<double>(n - 1) + 10.0));
}

TEST_CASE("profile CSV streamed: a bad row far down is refused with its line") {
  test::TempDir dir("stream-bad");
  std::string text = "t,v,w\n";
  for (int k = 0; k < 1000; ++k) text += std::to_string(k) + ",0,0\n";
  text += "1000,0,x\n";
  const std::string path = dir.write("bad.csv", text);
  try {
    streamProfileCsv(path, [](double, double, double) {});
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find(":1002") != std::string::npos);
  }
}

TEST_CASE("a profile whose time does not increase names the line") {
  test::TempDir dir("profile");
  const std::string p = dir.write("p.csv", "t,v,w\n0,0,0\n0.1,0.1,0\n0.1,0.2,0\n");
  try {
    readProfileCsv(p);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.where().line == 4);
    CHECK(e.where().field == "t");
    CHECK(std::string(e.what()).find("strictly increasing") != std::string::npos);
  }
  CHECK_THROWS_AS(readProfileCsv(dir.write("q.csv", "t,v\n0,0\n")), InputError);
  CHECK_THROWS_AS(readProfileCsv(dir.write("r.csv", "t,v,w\n0,nan,0\n1,0,0\n")), InputError);
  CHECK_THROWS_AS(readProfileCsv(dir.write("s.csv", "t,v,w\n0,abc,0\n1,0,0\n")), InputError);
}

TEST_CASE("a profile with absurd values or sample spacing is refused with its line") {
  test::TempDir dir("profile-ranges");
  try {
    readProfileCsv(dir.write("big.csv", "t,v,w\n0,0,0\n1,1e308,0\n"));
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.where().line == 3);
    CHECK(e.where().field == "v");
  }
  try {
    readProfileCsv(dir.write("tiny.csv", "t,v,w\n0,0,0\n1e-300,0.1,0\n"));
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.where().line == 3);
    CHECK(e.where().field == "t");
  }
}
