#include "fleet/sim/run_outputs.hpp"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "fleet/core/csv.hpp"
#include "fleet/core/output_schema.hpp"
#include "fleet/core/shortest_number.hpp"

namespace fleet {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t kTraceBuffer = 1 << 16;  // bytes gathered before each write

}  // namespace

std::string summaryJson(const RunSummary& s) {
  Json robots = Json::array();
  for (const RobotSummary& r : s.robots) {
    Json halts = Json::array();
    for (const HaltInterval& h : r.halts) halts.push_back({{"from", h.from}, {"to", h.to}});
    robots.push_back({{"name", r.name},
                      {"reached_goal", r.reachedGoal},
                      {"unreachable", r.unreachable},
                      {"deadlocked", r.deadlocked},
                      {"trapped", r.trapped},
                      {"arrival_time", r.arrivalTime ? Json(*r.arrivalTime) : Json(nullptr)},
                      {"path_length", r.pathLength},
                      {"idle_time", r.idleTime},
                      {"replans", r.replans},
                      {"detours", r.detours},
                      {"halts", halts},
                      {"waits_for", r.waitsFor}});
  }
  Json groups = Json::array();
  for (const GroupSummary& g : s.groups) {
    Json group = {{"robots", g.robots}, {"method", g.method}};
    if (!g.search.empty()) group["search"] = g.search;
    if (!g.reason.empty()) group["reason"] = g.reason;
    group["found"] = g.found;
    group["performance_index"] = g.performanceIndex;
    if (g.method == "spacetime") group["orders_tried"] = g.ordersTried;
    if (!g.proposals.empty()) {
      Json proposals = Json::array();
      for (const ProposalSummary& p : g.proposals) {
        Json one = {{"proposer", p.proposer}, {"found", p.found}, {"method", p.method}};
        if (p.found) one["performance_index"] = p.performanceIndex;
        if (p.method == "spacetime") one["orders_tried"] = p.ordersTried;
        proposals.push_back(one);
      }
      group["proposals"] = proposals;
    }
    groups.push_back(group);
  }
  Json deadlock = nullptr;
  if (!s.deadlocked.empty()) deadlock = {{"robots", s.deadlocked}, {"reason", s.deadlockReason}};
  const Json out = {{"schema_version", kOutputSchemaVersion},
                    {"world", s.world},
                    {"status", s.status},
                    {"time", s.time},
                    {"makespan", s.makespan},
                    {"robot_robot_contacts", s.robotRobotContacts},
                    {"robot_obstacle_contacts", s.robotObstacleContacts},
                    {"performance_index", s.performanceIndex},
                    {"frames_written", s.framesWritten},
                    {"coordination_rounds", s.coordinationRounds},
                    {"groups", groups},
                    {"deadlock", deadlock},
                    {"robots", robots}};
  return out.dump(2) + "\n";
}

std::string traceCsvHeader() {
  return "t,robot,x,y,vx,vy,mode\n";
}

void appendTraceCsvLine(std::string& out, const TraceRow& row, std::string_view quotedName) {
  appendShortest(out, row.time);
  out += ',';
  out += quotedName;
  out += ',';
  appendShortest(out, row.position.x());
  out += ',';
  appendShortest(out, row.position.y());
  out += ',';
  appendShortest(out, row.velocity.x());
  out += ',';
  appendShortest(out, row.velocity.y());
  out += ',';
  out += toString(row.mode);
  out += '\n';
}

std::string traceCsvLine(const TraceRow& row, const std::string& robot) {
  std::string out;
  appendTraceCsvLine(out, row, csvField(robot));
  return out;
}

std::string traceCsv(const Simulation& sim) {
  std::string out = traceCsvHeader();
  std::vector<std::string> names;
  for (const RobotSpec& r : sim.world().robots) names.push_back(csvField(r.name));
  for (const TraceRow& row : sim.trace())
    appendTraceCsvLine(out, row, names[static_cast<std::size_t>(row.robot)]);
  return out;
}

TraceCsvWriter::TraceCsvWriter(const std::string& path, std::vector<std::string> names,
                               int everySteps)
    : path_(path), everySteps_(everySteps) {
  if (everySteps < 1)
    throw std::invalid_argument("TraceCsvWriter: everySteps must be >= 1, got " +
                                std::to_string(everySteps));
  for (const std::string& name : names) names_.push_back(csvField(name));
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  buffer_ = traceCsvHeader();
  buffer_.reserve(kTraceBuffer + 4096);
}

TraceCsvWriter::~TraceCsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void TraceCsvWriter::append(const TraceRow& row) {
  const auto id = static_cast<std::size_t>(row.robot);
  if (id < names_.size())
    appendTraceCsvLine(buffer_, row, names_[id]);
  else
    appendTraceCsvLine(buffer_, row, std::to_string(row.robot));
  if (buffer_.size() >= kTraceBuffer) flush();
}

void TraceCsvWriter::row(const TraceRow& row) {
  const auto began = std::chrono::steady_clock::now();
  if (steps_ == 0 || row.time != stepTime_) {  // the first row of a step
    ++steps_;
    stepTime_ = row.time;
    held_.clear();
  }
  if (steps_ % static_cast<std::uint64_t>(everySteps_) == 0)
    append(row);
  else
    held_.push_back(row);  // written by close() if this step turns out to be the last
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
}

void TraceCsvWriter::flush() {
  if (file_ == nullptr || buffer_.empty()) return;
  if (!failed_ && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
    failed_ = true;
    error_ = errno;
  }
  buffer_.clear();
}

void TraceCsvWriter::close() {
  if (file_ == nullptr) return;
  for (const TraceRow& row : held_) append(row);  // the last step, if every-N skipped it
  held_.clear();
  flush();
  const bool closed = std::fclose(file_) == 0;
  if (!closed && !failed_) {
    failed_ = true;
    error_ = errno;
  }
  file_ = nullptr;
  if (failed_) throw std::runtime_error(path_ + ": cannot write: " + std::strerror(error_));
}

std::string pathsJson(const Simulation& sim) {
  Json robots = Json::array();
  for (const auto& agent : sim.agents()) {
    Json paths = Json::array();
    for (const PathRecord& p : agent->robot().paths()) {
      Json cells = Json::array();
      for (Cell c : p.cells) cells.push_back({c.x, c.y});
      paths.push_back({{"time", p.time},
                       {"reason", p.reason},
                       {"cost", p.cost},
                       {"expansions", p.expansions},
                       {"cells", cells}});
    }
    robots.push_back({{"name", sim.world().robots[agent->robot().id()].name}, {"paths", paths}});
  }
  const Json out = {
      {"schema_version", kOutputSchemaVersion}, {"world", sim.world().name}, {"robots", robots}};
  return out.dump(2) + "\n";
}

// coordinationJson: coordination_json.cpp

std::string scheduleJson(const std::vector<TimedPath>& robots,
                         const std::vector<std::string>& names) {
  // one waypoint a line: a long run stays readable and diffable
  std::string out =
      "{\n  \"schema_version\": " + std::to_string(kOutputSchemaVersion) + ",\n  \"robots\": [";
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const TimedPath& p = robots[i];
    const std::string name = static_cast<std::size_t>(p.robot) < names.size()
                                 ? names[static_cast<std::size_t>(p.robot)]
                                 : "robot" + std::to_string(p.robot);
    out += i == 0 ? "\n" : ",\n";
    out += "    {\"name\": " + Json(name).dump() + ", \"size\": " + Json(p.size).dump() +
           ", \"waypoints\": [";
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      const TimedPoint& q = p.points[k];
      out += k == 0 ? "\n" : ",\n";
      out += "      {\"x\": " + Json(q.position.x()).dump() +
             ", \"y\": " + Json(q.position.y()).dump() + ", \"t\": " + Json(q.time).dump() + "}";
    }
    out += p.points.empty() ? "]}" : "\n    ]}";
  }
  out += robots.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

std::string scheduleJson(const Simulation& sim) {
  std::vector<std::string> names;
  for (const RobotSpec& r : sim.world().robots) names.push_back(r.name);
  return scheduleJson(sim.schedule(), names);
}

void writeRunOutputs(const Simulation& sim, const RunSummary& summary, const std::string& dir,
                     bool traceStreamed) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create directory: " + ec.message());
  if (!traceStreamed) writeFileAtomically(dir + "/trace.csv", traceCsv(sim));
  writeFileAtomically(dir + "/paths.json", pathsJson(sim));
  writeFileAtomically(dir + "/coordination.json", coordinationJson(sim));
  writeFileAtomically(dir + "/schedule.json", scheduleJson(sim));
  writeFileAtomically(dir + "/summary.json", summaryJson(summary));
}

}  // namespace fleet
