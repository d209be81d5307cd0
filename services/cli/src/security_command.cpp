// securityInit: openssl for the keys and certificates, dds::security for the documents.
#include "passid/cli/security_command.hpp"

#include <sys/stat.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "passid/cli/child_process.hpp"
#include "passid/cli/json_io.hpp"
#include "passid/dds/security.hpp"

namespace passid::cli {

namespace fs = std::filesystem;

namespace {

// the extensions of the two CAs and of the identities (PKI-DH signs with ECDSA P-256); the
// permissions CA signs the documents itself (S/MIME), hence digitalSignature
constexpr const char* kOpensslConfig = R"([req]
distinguished_name = dn
prompt = no
[dn]
CN = passid
[ca]
basicConstraints = critical, CA:TRUE
keyUsage = critical, digitalSignature, keyCertSign, cRLSign
subjectKeyIdentifier = hash
[identity]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid
)";

std::string utc(std::chrono::system_clock::time_point t) {
  const std::time_t s = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream f(file);
  f << text;
  if (!f) throw std::runtime_error("security: cannot write " + file.string());
}

class Openssl {
 public:
  explicit Openssl(fs::path log) : log_(std::move(log)) {}
  void operator()(const std::string& step, std::vector<std::string> args) const {
    args.insert(args.begin(), exe_);
    ChildProcess p("openssl", args, log_.string());
    if (!p.waitFor(std::chrono::seconds(60))) {
      p.stop(std::chrono::seconds(1));
      throw std::runtime_error("security: openssl timed out: " + step + " (log: " + log_.string() +
                               ")");
    }
    if (p.exitCode() != 0)
      throw std::runtime_error("security: openssl failed (" + p.describeExit() + "): " + step +
                               " (log: " + log_.string() + ")");
  }

 private:
  std::string exe_ = "/usr/bin/openssl";
  fs::path log_;
};

}  // namespace

void securityInit(const std::string& dir_arg, bool force, int valid_days) {
  if (dir_arg.empty()) throw InputError("security init: no directory given");
  if (valid_days < 1)
    throw InputError("security init: --days " + std::to_string(valid_days) + " is not >= 1");
  const fs::path dir = fs::absolute(dir_arg);
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError("security init: " + dir.string() + " is not a directory");
  if (fs::exists(dir) && !fs::is_empty(dir) && !force)
    throw InputError("security init: " + dir.string() +
                     " already holds files (--force makes every key and certificate anew)");
  if (!fs::exists("/usr/bin/openssl"))
    throw std::runtime_error(
        "security init: /usr/bin/openssl is missing (apt-get install openssl)");
  const fs::path priv = dir / "private";
  fs::create_directories(priv);
  fs::permissions(priv, fs::perms::owner_all, fs::perm_options::replace);
  const fs::path cnf = priv / "openssl.cnf";
  writeText(cnf, kOpensslConfig);
  const Openssl openssl(priv / "openssl.log");
  const std::string days = std::to_string(valid_days);

  auto ca = [&](const std::string& name) {
    openssl("the " + name + " CA", {"req",         "-x509",
                                    "-config",     cnf.string(),
                                    "-extensions", "ca",
                                    "-newkey",     "ec",
                                    "-pkeyopt",    "ec_paramgen_curve:prime256v1",
                                    "-nodes",      "-sha256",
                                    "-days",       days,
                                    "-subj",       "/CN=passid_" + name + "_ca",
                                    "-keyout",     (priv / (name + "_ca.key")).string(),
                                    "-out",        (dir / (name + "_ca.pem")).string()});
  };
  ca("identity");
  ca("permissions");

  auto sign = [&](const std::string& what, const fs::path& in, const fs::path& out) {
    openssl("signing " + what, {"smime", "-sign", "-text", "-in", in.string(), "-out", out.string(),
                                "-signer", (dir / "permissions_ca.pem").string(), "-inkey",
                                (priv / "permissions_ca.key").string()});
  };
  writeText(priv / "governance.xml", dds::governanceXml());
  sign("the governance", priv / "governance.xml", dir / "governance.p7s");

  const auto now = std::chrono::system_clock::now();
  const std::string not_before = utc(now - std::chrono::hours(24));
  const std::string not_after = utc(now + std::chrono::hours(24) * valid_days);
  for (const dds::SecurityGrant& g : dds::securityGrants()) {
    const fs::path key = dir / (g.identity + ".key"), csr = priv / (g.identity + ".csr");
    openssl("the key of " + g.identity, {"req", "-new", "-config", cnf.string(), "-newkey", "ec",
                                         "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes",
                                         "-subj", "/" + dds::securitySubject(g.identity), "-keyout",
                                         key.string(), "-out", csr.string()});
    fs::permissions(key, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
    openssl("the certificate of " + g.identity, {"x509",
                                                 "-req",
                                                 "-in",
                                                 csr.string(),
                                                 "-CA",
                                                 (dir / "identity_ca.pem").string(),
                                                 "-CAkey",
                                                 (priv / "identity_ca.key").string(),
                                                 "-CAcreateserial",
                                                 "-CAserial",
                                                 (priv / "identity_ca.srl").string(),
                                                 "-sha256",
                                                 "-days",
                                                 days,
                                                 "-extfile",
                                                 cnf.string(),
                                                 "-extensions",
                                                 "identity",
                                                 "-out",
                                                 (dir / (g.identity + ".pem")).string()});
    const fs::path xml = priv / ("permissions_" + g.identity + ".xml");
    writeText(xml, dds::permissionsXml(g, not_before, not_after));
    sign("the permissions of " + g.identity, xml, dir / ("permissions_" + g.identity + ".p7s"));
  }
}

void addSecurityCommand(CLI::App& app) {
  CLI::App* security =
      app.add_subcommand("security", "DDS-Security: certificates and signed permissions");
  security->require_subcommand(1);
  CLI::App* init = security->add_subcommand(
      "init",
      "Make the CAs, an identity per component, operator and observer, and their "
      "signed governance and permissions in DIR (components/dds/README.md, Security)");
  struct Options {
    std::string dir;
    bool force = false;
    int days = 3650;
  };
  auto o = std::make_shared<Options>();
  init->add_option("DIR", o->dir, "directory to make (then: --security DIR)")->required();
  init->add_flag("--force", o->force, "replace what DIR already holds");
  init->add_option("--days", o->days, "validity of certificates and permissions")
      ->capture_default_str();
  init->callback([o] {
    securityInit(o->dir, o->force, o->days);
    std::cout << "passid: security: " << fs::absolute(o->dir).string()
              << ": CAs, identities and permissions of";
    for (const auto& g : dds::securityGrants()) std::cout << " " << g.identity;
    std::cout << "\n";
  });
}

}  // namespace passid::cli
