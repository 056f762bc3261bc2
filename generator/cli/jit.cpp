#include "jit.h"

#include "kanegen/atomic_file.h"
#include "kanegen/gen/autolev.h"
#include "model_record.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>

namespace kanegen::cli {

namespace fs = std::filesystem;

std::string cache_dir() {
  if (const char* d = std::getenv("KANEGEN_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (fs::path(x) / "kanegen").string();
  if (const char* h = std::getenv("HOME"); h && *h) return (fs::path(h) / ".cache" / "kanegen").string();
  return (fs::temp_directory_path() / fmt::format("kanegen-cache-{}", static_cast<long>(getuid()))).string();
}

namespace {

// run argv, stderr+stdout to log; returns the exit status
int run(const std::vector<std::string>& argv, const std::string& log) {
  pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start the compiler (fork failed)");
  if (pid == 0) {
    FILE* f = std::fopen(log.c_str(), "w");
    if (f) {
      dup2(fileno(f), 1);
      dup2(fileno(f), 2);
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    std::fprintf(stderr, "cannot run %s\n", args[0]);
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string tail(const std::string& path, size_t max_chars) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  std::string s = ss.str();
  return s.size() > max_chars ? "..." + s.substr(s.size() - max_chars) : s;
}

// the model interface headers: beside an installed kanegen (<prefix>/bin/kanegen ->
// <prefix>/include), wherever the prefix was moved; else the source tree it was built from
std::string runtime_include_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "include";
    if (fs::exists(installed / "kanegen" / "model_abi.h", ec)) return installed.string();
  }
  return KANEGEN_RUNTIME_INCLUDE_DIR;
}

// this machine's processor (model name and instruction-set flags of /proc/cpuinfo), for the cache
// key of code compiled with -march=native; empty where unknown (then the code is built for the
// compiler's default target)
std::string cpu_identity() {
  static const std::string id = [] {
    std::ifstream in("/proc/cpuinfo");
    std::string model, flags;
    for (std::string line; std::getline(in, line) && (model.empty() || flags.empty());) {
      if (model.empty() && line.rfind("model name", 0) == 0) model = line;
      if (flags.empty() && line.rfind("flags", 0) == 0) flags = line;
    }
    return model.empty() || flags.empty() ? std::string() : model + "\n" + flags;
  }();
  return id;
}

// the generated code's compiler flags: for this processor's instruction set (SIMD, FMA) unless
// KANEGEN_JIT_NATIVE=0 or the processor is unknown
std::vector<std::string> model_flags() {
  std::vector<std::string> flags = {"-O2", "-fno-math-errno", "-fPIC", "-shared", "-fvisibility=hidden",
                                    "-DKANEGEN_MODEL_SHARED"};
  const char* native = std::getenv("KANEGEN_JIT_NATIVE");
  if (!(native && std::string(native) == "0") && !cpu_identity().empty()) flags.push_back("-march=native");
  return flags;
}

// the compiler, its flags and the interface header: what a compiled model depends on besides its
// source (with -march=native, the processor too)
struct Toolchain {
  std::string compiler, include;
  std::vector<std::string> flags;
  std::string identity;
};

const Toolchain& toolchain() {
  static const Toolchain t = [] {
    Toolchain t;
    const char* cxx = std::getenv("KANEGEN_CXX");
    const char* inc = std::getenv("KANEGEN_INCLUDE_DIR");
    t.compiler = cxx && *cxx ? cxx : KANEGEN_JIT_CXX;
    t.include = inc && *inc ? inc : runtime_include_dir();
    t.flags = model_flags();
    t.identity = t.compiler;
    for (const auto& f : t.flags) t.identity += " " + f;
    if (std::find(t.flags.begin(), t.flags.end(), "-march=native") != t.flags.end()) t.identity += "\n" + cpu_identity();
    std::ifstream h(fs::path(t.include) / "kanegen" / "model_abi.h");
    std::stringstream ss;
    ss << h.rdbuf();
    t.identity += ss.str();
    return t;
  }();
  return t;
}

// this program's own code (the generator that derives models), for the model records' key
const std::string& program_identity() {
  static const std::string id = file_hash("/proc/self/exe").value_or("unknown");
  return id;
}

// the cache folder, created private to this user; refused when others can write to it
fs::path private_cache_dir() {
  fs::path dir = cache_dir();
  std::error_code ec;
  if (fs::create_directories(dir, ec)) fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create the model cache ({})", dir.string(), ec.message()));
  // the cache holds code that will be loaded: it must be this user's and not writable by others
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || st.st_uid != getuid() || (st.st_mode & (S_IWGRP | S_IWOTH)))
    throw std::runtime_error(fmt::format("{}: the model cache must belong to this user and be writable by no one else "
                                         "(set KANEGEN_CACHE_DIR)", dir.string()));
  return dir;
}

// compile into a unique temporary, then rename: concurrent runs never see a partial library
void compile(const std::string& source, const Toolchain& t, const fs::path& so) {
  std::error_code ec;
  const fs::path dir = so.parent_path();
  const std::string stem = fmt::format("{}.{}", so.stem().string(), getpid());
  fs::path src = dir / (stem + ".cpp"), tmp = dir / (stem + ".so"), log = dir / (stem + ".log");
  kanegen::write_file_atomically(src.string(), source);
  std::vector<std::string> argv = {t.compiler};
  argv.insert(argv.end(), t.flags.begin(), t.flags.end());
  for (const std::string& a : {"-I" + t.include, src.string(), std::string("-o"), tmp.string()}) argv.push_back(a);
  int rc = run(argv, log.string());
  if (rc != 0) {
    std::string msg = tail(log.string(), 2000);
    fs::remove(tmp, ec);
    throw std::runtime_error(fmt::format("compiling the generated model failed (exit {}); source kept at {}\n{}", rc,
                                         src.string(), msg));
  }
  fs::rename(tmp, so, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot store the compiled model ({})", so.string(), ec.message()));
  fs::remove(src, ec);
  fs::remove(log, ec);
}

// a library of the cache, touched (its last use, for kanegen cache); nothing when it does not
// load (truncated, another interface)
std::shared_ptr<ModelLibrary> open_cached(const fs::path& so) {
  std::error_code ec;
  if (!fs::exists(so, ec)) return nullptr;
  try {
    auto lib = ModelLibrary::open(so.string());
    fs::last_write_time(so, fs::file_time_type::clock::now(), ec);
    return lib;
  } catch (const std::exception&) {
    return nullptr;
  }
}

// the library compiled from source, as the cache names it: "<name>-<key>.so"
fs::path library_file(const std::string& source, const std::string& name) {
  return private_cache_dir() / fmt::format("{}-{}.so", name, gen::text_hash(source + "\n" + toolchain().identity));
}

std::shared_ptr<ModelLibrary> compile_and_load(const std::string& source, const std::string& name, fs::path& so) {
  so = library_file(source, name);
  if (auto lib = open_cached(so)) return lib;
  std::error_code ec;
  fs::remove(so, ec);
  compile(source, toolchain(), so);
  return ModelLibrary::open(so.string());
}

// the model loaded from its record, without deriving it; nothing when the record is stale or
// its library is gone
std::optional<RunnableModel> load_recorded(const std::string& record) {
  std::optional<ModelRecord> r = read_current_record(record);
  if (!r) return std::nullopt;
  RunnableModel m;
  m.library = open_cached(fs::path(record).parent_path() / r->library);
  if (!m.library) return std::nullopt;
  for (const auto& w : r->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  m.model = std::make_unique<Model>(m.library->abi());
  m.model->set_values(r->p_defaults, r->q_initial, r->u_initial);
  std::error_code ec;
  fs::last_write_time(record, fs::file_time_type::clock::now(), ec);
  return m;
}

// the record of a derived model file: its files and what loading needs
ModelRecord record_of(const std::string& model_path, const RunnableModel& m, const fs::path& so) {
  ModelRecord r;
  const gen::System& s = m.generated->system;
  r.library = so.filename().string();
  r.name = s.name;
  r.p_defaults = s.p_defaults;
  r.q_initial = s.q_initial;
  r.u_initial = s.u_initial;
  r.warnings = m.generated->warnings;
  std::vector<std::string> files = {fs::absolute(model_path).lexically_normal().string()};
  for (const std::string& f : s.files) files.push_back(fs::absolute(f).lexically_normal().string());
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  for (const std::string& f : files) {
    std::optional<std::string> h = file_hash(f);
    if (!h) throw std::runtime_error(f + ": read while deriving the model, now unreadable");
    r.files.emplace_back(f, *h);
  }
  return r;
}

}  // namespace

std::shared_ptr<ModelLibrary> compile_and_load(const std::string& source, const std::string& name) {
  fs::path so;
  return compile_and_load(source, name, so);
}

namespace {

RunnableModel make_runnable(gen::GeneratedModel generated, fs::path& so) {
  RunnableModel r;
  r.generated = std::move(generated);
  // compiled once for all of the model file's values, which are given here
  r.library = compile_and_load(r.generated->code.source_without_values, r.generated->system.name, so);
  r.model = std::make_unique<Model>(r.library->abi());
  const gen::System& s = r.generated->system;
  r.model->set_values(s.p_defaults, s.q_initial, s.u_initial);
  return r;
}

}  // namespace

RunnableModel make_runnable(gen::GeneratedModel generated) {
  fs::path so;
  return make_runnable(std::move(generated), so);
}

RunnableModel load_runnable_model(const std::string& model_path, Equations equations) {
  // an Autolev listing's macro files are not among the files its import lists: never recorded
  const bool recorded = !gen::is_autolev_file(model_path);
  const std::string record = record_path(private_cache_dir().string(), model_path,
                                         program_identity() + "\n" + toolchain().identity);
  if (recorded && equations == Equations::not_needed)
    if (std::optional<RunnableModel> m = load_recorded(record)) return std::move(*m);
  gen::GeneratedModel g = gen::generate_model(model_path);
  for (const auto& w : g.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  fs::path so;
  RunnableModel m = make_runnable(std::move(g), so);
  if (recorded) write_record(record, record_of(model_path, m, so));
  return m;
}

}  // namespace kanegen::cli
