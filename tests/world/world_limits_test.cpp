// Issue 14, the input side: each hostile world is a located error at load time (file, line,
// column, field), checked against the limits of include/fleet/world/limits.hpp, instead of an
// abort, an internal error or a failure after the run.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/limits.hpp"
#include "fleet/world/world_loader.hpp"
#include "support/temp_dir.hpp"
#include "support/thrown_error.hpp"
#include "support/world_text.hpp"

namespace fleet {
namespace {

using testing::errorOf;
using testing::kGrid;
using testing::kJay;
using testing::TempDir;
using testing::withRobot;

std::string errorOfFile(const std::string& path) {
  return testing::thrownError([&] { loadWorld(path); });
}

// ---- robot size and speed -----------------------------------------------------------------

TEST(WorldLimits, ARobotTooSmallForThePhysicsIsRejected) {
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], size: 0.0003}")),
            "inline.yaml:3:54: robots[0].size: 0.0003 cells is below the minimum of 0.05 cells "
            "(the physics cannot resolve a smaller body)");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], size: 0.05}")),
            "no error");
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], size: 101}")),
            "inline.yaml:3:54: robots[0].size: must be a finite number > 0 and <= 100, found 101");
}

TEST(WorldLimits, ACrawlingRobotIsRejected) {
  // one of two crossing robots at 1e-8 cells/s ended in "coordination: axis too long"
  const std::string crossing =
      "grid: {width: 21, height: 21}\nrobots:\n"
      "  - {name: Jay, start: [0, 10], goal: [20, 10]}\n"
      "  - {name: Stella, start: [10, 0], goal: [10, 20], speed: 0.00000001}\n";
  EXPECT_EQ(errorOf(crossing),
            "inline.yaml:4:59: robots[1].speed: 0.00000001 cells/s is below the minimum of "
            "0.001 cells/s");
}

TEST(WorldLimits, SpeedsSoFarApartThatTheCoordinationAxesGrowTooLongAreRejected) {
  // 441 free cells: a path is under 624 cells; at 1e6 cells/s the team's step is 5e-7 s, and
  // the robot at 0.001 cells/s would need over 1e12 of them
  const std::string team =
      "grid: {width: 21, height: 21}\nrobots:\n"
      "  - {name: Jay, start: [0, 10], goal: [20, 10], speed: 1000000}\n"
      "  - {name: Stella, start: [10, 0], goal: [10, 20], speed: 0.001}\n";
  const std::string error = errorOf(team);
  EXPECT_EQ(error.rfind("inline.yaml:4:59: robots[1].speed: 0.001 cells/s is too slow beside the "
                        "fastest robot's 1000000 cells/s on this grid of 441 free cells",
                        0),
            0u)
      << error;
  // on the largest grid, equal speeds are fine and speeds 10 apart are not
  const std::string large =
      "grid: {width: 2048, height: 2048}\nrobots:\n"
      "  - {name: Jay, start: [0, 10], goal: [2000, 10]}\n"
      "  - {name: Stella, start: [10, 0], goal: [10, 2000], speed: ";
  EXPECT_EQ(errorOf(large + "1}\n"), "no error");
  EXPECT_EQ(errorOf(large + "0.1}\n"),
            "inline.yaml:4:61: robots[1].speed: 0.1 cells/s is too slow beside the fastest "
            "robot's 1 cells/s on this grid of 4194304 free cells: coordinating them could take "
            "118632833 steps, more than the limit of 100000000; give at least 0.119 cells/s");
  EXPECT_EQ(errorOf(large + "0.119}\n"), "no error");
  // the same speeds alone, or speeds 100 apart, are fine
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 0], goal: [20, 20], speed: 0.001}")),
            "no error");
  EXPECT_EQ(errorOf("grid: {width: 21, height: 21}\nrobots:\n"
                    "  - {name: Jay, start: [0, 10], goal: [20, 10], speed: 100}\n"
                    "  - {name: Stella, start: [10, 0], goal: [10, 20]}\n"),
            "no error");
}

// ---- steps x robots -------------------------------------------------------------------------

TEST(WorldLimits, TooManyRobotStepsAreRejected) {
  // 1e8 steps (within the step limit) for two robots ended in std::bad_alloc after a minute
  EXPECT_EQ(errorOf(testing::kTwoRobots + "sim: {dt: 1e-9, max_time: 0.1}\n"),
            "inline.yaml:5:11: sim.dt: sim.max_time / sim.dt is 100000000 steps for 2 robots, "
            "200000000 robot-steps, more than the limit of 20000000");
  EXPECT_EQ(errorOf(withRobot(kJay, "sim: {dt: 0.001, max_time: 20000}\n")), "no error");
  EXPECT_EQ(errorOf(withRobot(kJay, "sim: {max_time: 20000, dt: 0.001}\n")), "no error");
  EXPECT_EQ(errorOf(withRobot(kJay, "sim: {max_time: 20001, dt: 0.001}\n")),
            "inline.yaml:4:28: sim.dt: sim.max_time / sim.dt is 20001000 steps for 1 robot, "
            "20001000 robot-steps, more than the limit of 20000000");
  // the default sim (18000 steps) allows the most robots a world may have (1000); 400 s do not
  std::string team = "grid: {width: 40, height: 40}\nrobots:\n";
  for (int i = 0; i < 1000; ++i)
    team += "  - {name: r" + std::to_string(i) + ", start: [" + std::to_string(i % 40) + ", " +
            std::to_string(i / 40) + "], goal: [" + std::to_string(i % 40) + ", " +
            std::to_string(39 - i / 40) + "]}\n";
  EXPECT_EQ(errorOf(team), "no error");
  EXPECT_EQ(errorOf(team + "sim: {max_time: 400}\n"),
            "inline.yaml:1003:6: sim.dt: sim.max_time / sim.dt is 24000 steps for 1000 "
            "robots, 24000000 robot-steps, more than the limit of 20000000");
}

// ---- strings ----------------------------------------------------------------------------------

TEST(WorldLimits, InvalidUtf8InAnyStringIsRejected) {
  EXPECT_EQ(errorOf(withRobot("{name: \"J\xff"
                              "y\", start: [0, 0], goal: [20, 20]}")),
            "inline.yaml:3:12: robots[0].name: is not valid UTF-8 (byte 2 of the string)");
  EXPECT_EQ(errorOf("name: \"w\xc3\"\n" + withRobot(kJay)),
            "inline.yaml:1:7: name: is not valid UTF-8 (byte 2 of the string)");
  // an overlong '/' and a UTF-16 surrogate are invalid too
  EXPECT_EQ(errorOf("name: \"\xc0\xaf\"\n" + withRobot(kJay)),
            "inline.yaml:1:7: name: is not valid UTF-8 (byte 1 of the string)");
  EXPECT_EQ(errorOf("name: \"a\xed\xa0\x80\"\n" + withRobot(kJay)),
            "inline.yaml:1:7: name: is not valid UTF-8 (byte 2 of the string)");
  EXPECT_EQ(errorOf(withRobot(kJay, "render: {view: \"top\xfe\"}\n")),
            "inline.yaml:4:16: render.view: is not valid UTF-8 (byte 4 of the string)");
}

TEST(WorldLimits, NamesAreCountedInCharacters) {
  std::string e33;
  for (int i = 0; i < 33; ++i) e33 += "\xc3\xa9";  // 33 x "é": 66 bytes, 33 characters
  EXPECT_EQ(errorOf("name: " + e33 + "\n" +
                    withRobot("{name: " + e33 + ", start: [0, 0], goal: [1, 1]}")),
            "no error");
  std::string e64;
  for (int i = 0; i < 64; ++i) e64 += "\xc3\xa9";
  EXPECT_EQ(errorOf("name: " + e64 + "\n" + withRobot(kJay)), "no error");
  EXPECT_EQ(errorOf("name: " + e64 + "x\n" + withRobot(kJay)),
            "inline.yaml:1:7: name: is 65 characters long, longer than 64 characters");
  // a world name of a few hundred characters used to fail only when the outputs were written
  EXPECT_EQ(errorOf("name: " + std::string(300, 'w') + "\n" + withRobot(kJay)),
            "inline.yaml:1:7: name: is 300 characters long, longer than 64 characters");
  EXPECT_EQ(errorOf(withRobot("{name: " + std::string(65, 'j') + ", start: [0, 0], goal: [1, 1]}")),
            "inline.yaml:3:12: robots[0].name: is 65 characters long, longer than 64 characters");
}

TEST(WorldLimits, ControlCharactersInNamesAreRejected) {
  EXPECT_EQ(errorOf("name: \"bell\\a\"\n" + withRobot(kJay)),
            "inline.yaml:1:7: name: must not contain control characters");
  EXPECT_EQ(errorOf("name: \"esc\\e[31m\"\n" + withRobot(kJay)),
            "inline.yaml:1:7: name: must not contain control characters");
  EXPECT_EQ(errorOf("name: \"del\\x7f\"\n" + withRobot(kJay)),
            "inline.yaml:1:7: name: must not contain control characters");
  EXPECT_EQ(errorOf(withRobot("{name: \"J\\ty\", start: [0, 0], goal: [1, 1]}")),
            "inline.yaml:3:12: robots[0].name: must not contain control characters");
}

TEST(WorldLimits, WorldNamesThatArePathsAreRejected) {
  for (const std::string name : {"../../escaped_world", "/", "a/b", "\"a\\\\b\""}) {
    EXPECT_EQ(errorOf("name: " + name + "\n" + withRobot(kJay)),
              "inline.yaml:1:7: name: must not contain '/' or '\\' (the name names output files "
              "and directories)")
        << name;
  }
  for (const std::string name : {".", "\"..\""}) {
    EXPECT_EQ(errorOf("name: " + name + "\n" + withRobot(kJay)),
              "inline.yaml:1:7: name: must not be \".\" or \"..\" (the name names output files "
              "and directories)")
        << name;
  }
  EXPECT_EQ(errorOf("name: ..a\n" + withRobot(kJay)), "no error");
}

TEST(WorldLimits, ADefaultNameFromABadFileNameIsRejected) {
  const TempDir dir;
  const std::string world = dir.write("..yaml", withRobot(kJay));  // stem "."
  EXPECT_EQ(errorOfFile(world),
            world +
                ":1:1: name: the file name's stem \".\", the default world name, must not be "
                "\".\" or \"..\" (the name names output files and directories); give a name:");
  EXPECT_EQ(errorOfFile(dir.write("ok.yaml", withRobot(kJay))), "no error");
}

// ---- frames -------------------------------------------------------------------------------------

TEST(WorldLimits, FrameSidesAreThoseOfDashDashSize) {
  EXPECT_EQ(errorOf(withRobot(kJay, "render: {width: 16384, height: 16384}\n")),
            "inline.yaml:4:17: render.width: must be an integer in 16..8192, found 16384");
  EXPECT_EQ(errorOf(withRobot(kJay, "render: {width: 8192, height: 15}\n")),
            "inline.yaml:4:31: render.height: must be an integer in 16..8192, found 15");
  EXPECT_EQ(errorOf(withRobot(kJay, "render: {width: 8192, height: 16}\n")), "no error");
  EXPECT_EQ(limits::kMaxFramePixels, 8192LL * 8192);
}

// ---- input files --------------------------------------------------------------------------------

TEST(WorldLimits, ANonRegularHeightmapIsRefusedAtOnce) {
  const TempDir dir;
  const std::string png = dir.path("fifo.png");
  ASSERT_EQ(::mkfifo(png.c_str(), 0600), 0);
  std::filesystem::create_directories(dir.path("dir.png"));
  const auto world = [&](const std::string& file) {
    return dir.write("w.yaml", kGrid + "terrain:\n  heightmap: {png: " + file +
                                   ", scale: 1}\nrobots:\n  - " + kJay + "\n");
  };
  std::string w = world("/dev/zero");
  EXPECT_EQ(errorOfFile(w), w + ":3:20: terrain.heightmap.png: heightmap file \"/dev/zero\" is a "
                                "character device, not a regular file");
  w = world("fifo.png");
  EXPECT_EQ(errorOfFile(w), w + ":3:20: terrain.heightmap.png: heightmap file \"" + png +
                                "\" is a FIFO, not a regular file");
  w = world("dir.png");
  EXPECT_EQ(errorOfFile(w), w + ":3:20: terrain.heightmap.png: heightmap file \"" +
                                dir.path("dir.png") + "\" is a directory, not a regular file");
}

TEST(WorldLimits, NonRegularOrHugeMapsAndScenariosAreRefused) {
  const TempDir dir;
  const std::string fifo = dir.path("m.map");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string w = dir.write("w.yaml", "map: {movingai: m.map}\nrobots:\n  - " + kJay + "\n");
  EXPECT_EQ(errorOfFile(w),
            w + ":1:17: map.movingai: map file \"" + fifo + "\" is a FIFO, not a regular file");
  // a sparse file just over the limit: nothing is read
  const std::string big = dir.path("big.map");
  std::ofstream(big).close();
  std::filesystem::resize_file(big, limits::kMaxInputFileBytes + 1);
  w = dir.write("w.yaml", "map: {movingai: big.map}\nrobots:\n  - " + kJay + "\n");
  EXPECT_EQ(errorOfFile(w), w + ":1:17: map.movingai: map file \"" + big + "\" is " +
                                std::to_string(limits::kMaxInputFileBytes + 1) +
                                " bytes, more than the limit of 96 MiB");
  dir.write("e.map", "type octile\nheight 4\nwidth 4\nmap\n....\n....\n....\n....\n");
  w = dir.write("w.yaml", "map: {movingai: e.map}\nscenario: {movingai: /dev/zero, agents: 1}\n");
  EXPECT_EQ(errorOfFile(w), w + ":2:22: scenario.movingai: scenario file \"/dev/zero\" is a "
                                "character device, not a regular file");
  // the world file itself
  EXPECT_EQ(errorOfFile("/dev/zero"), "/dev/zero: is a character device, not a regular file");
  EXPECT_EQ(errorOfFile(fifo), fifo + ": is a FIFO, not a regular file");
}

// ---- footprints ---------------------------------------------------------------------------------

// an 11x7 room split by a wall at x = 5 with a one-cell gap at y = 3
const std::string kCorridor =
    "grid: {width: 11, height: 7}\n"
    "obstacles:\n  - {rect: [5, 0, 5, 2]}\n  - {rect: [5, 4, 5, 6]}\n";

TEST(WorldLimits, AWideRobotThatCannotPassTheOnlyCorridorIsRejected) {
  EXPECT_EQ(errorOf(kCorridor + "robots:\n  - {name: Big, start: [2, 3], goal: [8, 3], size: 2}\n"),
            "inline.yaml:6:52: robots[0].size: no route from (2,3) to (8,3) is wide enough: the "
            "footprint of size 2 and its clearance of 0.05 cells reach the 3x3 cells around its "
            "centre, and every way between them passes fewer free cells side by side");
  // a robot of size 1 (or less) passes; a wide one passes a wide enough gap
  EXPECT_EQ(errorOf(kCorridor + "robots:\n  - {name: Big, start: [2, 3], goal: [8, 3], size: 1}\n"),
            "no error");
  const std::string threeWide =  // the gap is y = 2..4
      "grid: {width: 11, height: 7}\n"
      "obstacles:\n  - {rect: [5, 0, 5, 1]}\n  - {rect: [5, 5, 5, 6]}\n";
  EXPECT_EQ(
      errorOf(threeWide + "robots:\n  - {name: Big, start: [2, 3], goal: [8, 3], size: 2.9}\n"),
      "no error");
  // a footprint of exactly 3 cells would touch both sides of a three-cell gap: Box2D reports
  // touching as a contact, so it needs five free cells side by side
  EXPECT_NE(errorOf(threeWide + "robots:\n  - {name: Big, start: [2, 3], goal: [8, 3], size: 3}\n")
                .find("no route from (2,3) to (8,3) is wide enough"),
            std::string::npos);
  const std::string fiveWide =  // the gap is y = 2..6
      "grid: {width: 11, height: 9}\n"
      "obstacles:\n  - {rect: [5, 0, 5, 1]}\n  - {rect: [5, 7, 5, 8]}\n";
  EXPECT_EQ(errorOf(fiveWide + "robots:\n  - {name: Big, start: [2, 4], goal: [8, 4], size: 3}\n"),
            "no error");
  // a goal no robot can reach is left to the run (status unreachable), not a load error
  const std::string closed = "grid: {width: 11, height: 7}\nobstacles:\n  - {rect: [5, 0, 5, 6]}\n";
  EXPECT_EQ(errorOf(closed + "robots:\n  - {name: Big, start: [2, 3], goal: [8, 3], size: 2}\n"),
            "no error");
}

TEST(WorldLimits, AWideRobotMustFitAtItsStartAndGoal) {
  EXPECT_EQ(errorOf(kCorridor + "robots:\n  - {name: Big, start: [4, 3], goal: [8, 3], size: 2}\n"),
            "inline.yaml:6:24: robots[0].start: start cell (4,3): the footprint of size 2 and its "
            "clearance of 0.05 cells reach the 3x3 cells around its centre and it overlaps the "
            "blocked cell (5,2)");
  EXPECT_EQ(
      errorOf(kCorridor + "robots:\n  - {name: Big, start: [2, 3], goal: [10, 3], size: 2}\n"),
      "inline.yaml:6:38: robots[0].goal: goal cell (10,3): the footprint of size 2 and its "
      "clearance of 0.05 cells reach the 3x3 cells around its centre and it leaves the 11x7 grid");
  // 3 reaches two cells beyond its own (3 / 2 + 0.05 > 1.5): at (2,3) it would touch the wall
  // at x = 5 and leave the grid
  EXPECT_NE(
      errorOf(kCorridor + "robots:\n  - {name: Big, start: [3, 3], goal: [8, 3], size: 3}\n")
          .find("start cell (3,3): the footprint of size 3 and its clearance of 0.05 cells "
                "reach the 5x5 cells around its centre and it overlaps the blocked cell (5,1)"),
      std::string::npos);
  // 1.5 reaches one cell beyond its own (1.5 / 2 + 0.05 > 0.5)
  EXPECT_EQ(errorOf(withRobot("{name: Jay, start: [0, 5], goal: [20, 20], size: 1.5}"))
                .rfind("inline.yaml:3:24: robots[0].start: start cell (0,5): the footprint of size "
                       "1.5 and its clearance of 0.05 cells reach the 3x3 cells around its centre "
                       "and it leaves the 21x21 grid",
                       0),
            0u);
}

TEST(WorldLimits, WideRobotsMayNotStartOrEndTouching) {
  // two robots of size 2.5 two cells apart overlap at t = 0 (seeded wide teams found it: a
  // robot-robot contact and a deadlock at the first step)
  EXPECT_EQ(errorOf(withRobot("{name: Ana, start: [2, 3], goal: [18, 2], size: 2.5}\n"
                              "  - {name: Ben, start: [2, 5], goal: [18, 8], size: 2.5}")),
            "inline.yaml:4:24: robots[1].start: robots \"Ana\" and \"Ben\" start too close: (2,3) "
            "and (2,5) are 2 cells apart, and their footprints (sizes 2.5 and 2.5) with the safety "
            "margin of 0.1 need at least 2.6 cells between centres along x or y");
  // goals whose footprints with the margin overlap could never both be reached
  EXPECT_NE(errorOf(withRobot("{name: Ana, start: [2, 11], goal: [18, 10], size: 1.5}\n"
                              "  - {name: Ben, start: [2, 3], goal: [18, 8], size: 2.5}"))
                .find("robots[1].goal: robots \"Ana\" and \"Ben\" goal too close: (18,10) and "
                      "(18,8) are 2 cells apart"),
            std::string::npos);
  // neighbouring cells are fine for robots of the default size, three cells for these two
  EXPECT_EQ(errorOf(withRobot("{name: Ana, start: [2, 3], goal: [18, 2]}\n"
                              "  - {name: Ben, start: [2, 4], goal: [18, 3]}")),
            "no error");
  EXPECT_EQ(errorOf(withRobot("{name: Ana, start: [2, 3], goal: [18, 2], size: 2.5}\n"
                              "  - {name: Ben, start: [2, 6], goal: [18, 5], size: 2.5}")),
            "no error");
}

}  // namespace
}  // namespace fleet
