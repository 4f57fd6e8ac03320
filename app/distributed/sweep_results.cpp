#include "app/distributed/sweep_results.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "tracer/base/atomic_file.h"
#include "tracer/base/error.h"
#include "tracer/base/read_file.h"

namespace tracelab {
namespace {

constexpr size_t kMaxRowBytes = 1 << 16;

// One line of text: tabs and line breaks would split the field.
std::string one_line(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  return out;
}

std::string number(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string csv_field(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

}  // namespace

const char* job_status_name(JobStatus status) {
  switch (status) {
    case JobStatus::done:
      return "done";
    case JobStatus::failed:
      return "failed";
    case JobStatus::not_done:
      break;
  }
  return "not done";
}

std::string encode_row(const SweepRow& r) {
  std::ostringstream out;
  const auto put = [&](const char* key, const std::string& value) {
    out << key << '\t' << one_line(value) << '\n';
  };
  put("tracelab-sweep-row", "1");
  put("job_id", r.job_id);
  put("line", std::to_string(r.line));
  put("job", r.job);
  put("status", job_status_name(r.status));
  put("error", r.error);
  put("rank", std::to_string(r.rank));
  put("job_seconds", number(r.job_seconds));
  put("handout_ms", number(r.handout_ms));
  put("scene", r.scene);
  put("stage", r.stage);
  for (const auto& [key, value] : {std::pair{"width", r.width},
                                   {"height", r.height},
                                   {"threads", r.threads},
                                   {"spp", r.spp},
                                   {"light_samples", r.light_samples},
                                   {"bounces", r.bounces},
                                   {"runs", r.runs},
                                   {"measured_error", int(r.measured_error)}})
    put(key, std::to_string(value));
  put("best_ms", number(r.best_ms));
  put("median_ms", number(r.median_ms));
  put("mrays_per_s", number(r.mrays_per_second));
  put("rmse", number(r.rmse));
  put("psnr_db", number(r.psnr_db));
  return out.str();
}

std::optional<SweepRow> decode_row(const std::string& text) {
  std::map<std::string, std::string> fields;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const size_t tab = line.find('\t');
    if (tab == std::string::npos) return std::nullopt;
    fields[line.substr(0, tab)] = line.substr(tab + 1);
  }
  if (fields["tracelab-sweep-row"] != "1") return std::nullopt;
  bool ok = true;
  const auto real = [&](const char* key) {
    const auto found = fields.find(key);
    if (found == fields.end()) {
      ok = false;
      return 0.0;
    }
    char* end = nullptr;
    const double value = std::strtod(found->second.c_str(), &end);
    if (found->second.empty() || *end != '\0') ok = false;
    return value;
  };
  const auto integer = [&](const char* key) {
    const double value = real(key);
    if (!(value >= -1e9 && value <= 1e9)) ok = false;
    return ok ? int(value) : 0;
  };
  SweepRow r;
  r.job_id = fields["job_id"];
  r.line = integer("line");
  r.job = fields["job"];
  const std::string status = fields["status"];
  r.status = status == "done"     ? JobStatus::done
             : status == "failed" ? JobStatus::failed
                                  : JobStatus::not_done;
  r.error = fields["error"];
  r.rank = integer("rank");
  r.job_seconds = real("job_seconds");
  r.handout_ms = real("handout_ms");
  r.scene = fields["scene"];
  r.stage = fields["stage"];
  r.width = integer("width");
  r.height = integer("height");
  r.threads = integer("threads");
  r.spp = integer("spp");
  r.light_samples = integer("light_samples");
  r.bounces = integer("bounces");
  r.runs = integer("runs");
  r.measured_error = integer("measured_error") != 0;
  r.best_ms = real("best_ms");
  r.median_ms = real("median_ms");
  r.mrays_per_second = real("mrays_per_s");
  r.rmse = real("rmse");
  r.psnr_db = real("psnr_db");
  if (!ok) return std::nullopt;
  return r;
}

void prepare_results_folder(const std::string& folder) {
  std::error_code error;
  if (std::filesystem::exists(folder, error) && !std::filesystem::is_directory(folder, error))
    throw tracer::InputError("--out " + folder + ": not a folder");
  std::filesystem::create_directories(folder, error);
  if (error)
    throw tracer::OutputError("--out " + folder + ": cannot create the folder: " + error.message());
}

std::string row_path(const std::string& folder, const SweepJob& job) {
  return folder + "/" + job.id + ".row";
}

void write_row(const std::string& folder, const SweepRow& row) {
  tracer::write_file_atomically(folder + "/" + row.job_id + ".row", encode_row(row), "sweep row");
}

std::optional<SweepRow> read_done_row(const std::string& folder, const SweepJob& job) {
  const std::string path = row_path(folder, job);
  if (!tracer::is_regular_file(path)) return std::nullopt;
  try {
    std::optional<SweepRow> row =
        decode_row(tracer::read_regular_file(path, "sweep row", kMaxRowBytes));
    if (row && row->status == JobStatus::done && row->job_id == job.id && row->job == job.text)
      return row;
    if (!row)
      std::fprintf(stderr, "tracelab: warning: %s: not a sweep row; the job runs again\n",
                   path.c_str());
  } catch (const tracer::InputError& e) {
    std::fprintf(stderr, "tracelab: warning: %s; the job runs again\n", e.what());
  }
  return std::nullopt;
}

std::string markdown_table(const std::vector<SweepRow>& rows) {
  std::ostringstream out;
  out << "| line | job | status | size | stage | threads | spp | light samples | bounces | runs | "
         "best ms | median ms | Mrays/s | RMSE | PSNR dB | rank | job s | error |\n";
  out << "|---:|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const SweepRow& r : rows) {
    std::string job = r.job;
    for (char& c : job)
      if (c == '|') c = '/';
    out << "| " << r.line << " | `" << job << "` | " << job_status_name(r.status) << " | ";
    if (r.status == JobStatus::done) {
      out << r.width << "x" << r.height << " | " << r.stage << " | " << r.threads << " | " << r.spp
          << " | " << r.light_samples << " | " << r.bounces << " | " << r.runs << " | "
          << fixed(r.best_ms, 2) << " | " << fixed(r.median_ms, 2) << " | "
          << fixed(r.mrays_per_second, 2) << " | "
          << (r.measured_error ? fixed(r.rmse, 5) : std::string("")) << " | "
          << (r.measured_error ? fixed(r.psnr_db, 2) : std::string("")) << " | " << r.rank << " | "
          << fixed(r.job_seconds, 1) << " | |\n";
    } else {
      std::string error = r.error;
      for (char& c : error)
        if (c == '|') c = '/';
      out << "| | | | | | | | | | | | "
          << (r.status == JobStatus::failed ? std::to_string(r.rank) : "") << " | | " << error
          << " |\n";
    }
  }
  return out.str();
}

std::string csv_table(const std::vector<SweepRow>& rows) {
  std::ostringstream out;
  out << "line,job,status,width,height,stage,threads,spp,light_samples,bounces,runs,best_ms,"
         "median_ms,mrays_per_s,rmse,psnr_db,rank,job_seconds,error\n";
  for (const SweepRow& r : rows) {
    const bool done = r.status == JobStatus::done;
    const auto n = [&](double value) { return done ? number(value) : std::string(); };
    const auto i = [&](int value) { return done ? std::to_string(value) : std::string(); };
    out << r.line << "," << csv_field(r.job) << "," << job_status_name(r.status) << ","
        << i(r.width) << "," << i(r.height) << "," << (done ? csv_field(r.stage) : "") << ","
        << i(r.threads) << "," << i(r.spp) << "," << i(r.light_samples) << "," << i(r.bounces)
        << "," << i(r.runs) << "," << n(r.best_ms) << "," << n(r.median_ms) << ","
        << n(r.mrays_per_second) << "," << (done && r.measured_error ? number(r.rmse) : "") << ","
        << (done && r.measured_error ? number(r.psnr_db) : "") << ","
        << (r.status == JobStatus::not_done ? "" : std::to_string(r.rank)) << ","
        << (r.status == JobStatus::not_done ? "" : number(r.job_seconds)) << ","
        << csv_field(r.error) << "\n";
  }
  return out.str();
}

}  // namespace tracelab
