#include <cstdio>
#include "jit.h"

#include "kanegen/atomic_file.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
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

}  // namespace

std::shared_ptr<ModelLibrary> compile_and_load(const std::string& source, const std::string& name) {
  fs::path dir = cache_dir();
  std::error_code ec;
  if (fs::create_directories(dir, ec)) fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create the model cache ({})", dir.string(), ec.message()));
  // the cache holds code that will be loaded: it must be this user's and not writable by others
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || st.st_uid != getuid() || (st.st_mode & (S_IWGRP | S_IWOTH)))
    throw std::runtime_error(fmt::format("{}: the model cache must belong to this user and be writable by no one else "
                                         "(set KANEGEN_CACHE_DIR)", dir.string()));
  const char* cxx = std::getenv("KANEGEN_CXX");
  const char* inc = std::getenv("KANEGEN_INCLUDE_DIR");
  const std::string compiler = cxx && *cxx ? cxx : KANEGEN_JIT_CXX;
  const std::string include = inc && *inc ? inc : runtime_include_dir();
  const std::vector<std::string> flags = model_flags();
  // the key: the generated source, the compiler and its flags (with -march=native, the processor),
  // and the interface header it includes
  std::string key_text = source + "\n" + compiler;
  for (const auto& f : flags) key_text += " " + f;
  if (std::find(flags.begin(), flags.end(), "-march=native") != flags.end()) key_text += "\n" + cpu_identity();
  {
    std::ifstream h(fs::path(include) / "kanegen" / "model_abi.h");
    std::stringstream ss;
    ss << h.rdbuf();
    key_text += ss.str();
  }
  const std::string key = gen::text_hash(key_text);
  fs::path so = dir / fmt::format("{}-{}.so", name, key);
  // a library that no longer loads (truncated, other ABI) is built again
  if (fs::exists(so)) {
    try {
      auto lib = ModelLibrary::open(so.string());
      fs::last_write_time(so, fs::file_time_type::clock::now(), ec);  // its last use, for kanegen cache
      return lib;
    } catch (const std::exception&) {
      fs::remove(so, ec);
    }
  }
  {
    // compile into a unique temporary, then rename: concurrent runs never see a partial library
    std::string stem = fmt::format("{}-{}.{}", name, key, getpid());
    fs::path src = dir / (stem + ".cpp"), tmp = dir / (stem + ".so"), log = dir / (stem + ".log");
    kanegen::write_file_atomically(src.string(), source);
    std::vector<std::string> argv = {compiler};
    argv.insert(argv.end(), flags.begin(), flags.end());
    for (const std::string& a : {"-I" + include, src.string(), std::string("-o"), tmp.string()}) argv.push_back(a);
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
  return ModelLibrary::open(so.string());
}

RunnableModel make_runnable(gen::GeneratedModel generated) {
  RunnableModel r;
  r.generated = std::move(generated);
  // compiled once for all of the model file's values, which are given here
  r.library = compile_and_load(r.generated.code.source_without_values, r.generated.system.name);
  r.model = std::make_unique<Model>(r.library->abi());
  const gen::System& s = r.generated.system;
  r.model->set_values(s.p_defaults, s.q_initial, s.u_initial);
  return r;
}

RunnableModel load_runnable_model(const std::string& model_path) {
  gen::GeneratedModel g = gen::generate_model(model_path);
  for (const auto& w : g.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  return make_runnable(std::move(g));
}

}  // namespace kanegen::cli
