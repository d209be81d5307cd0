// `passid security init DIR`: the certificate authorities, identities and signed documents of a
// secured passid system (DDS-Security), made with Debian's openssl.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace passid::cli {

/// Makes DIR (refused when it holds files, unless force): identity_ca.pem, permissions_ca.pem,
/// governance.p7s, and per identity of dds::securityGrants() <id>.pem, <id>.key and
/// permissions_<id>.p7s; the CA keys and the unsigned documents in DIR/private (mode 0700).
/// Throws InputError on a bad DIR, std::runtime_error when openssl fails (naming the step and its
/// log, DIR/private/openssl.log).
void securityInit(const std::string& dir, bool force, int valid_days);

void addSecurityCommand(CLI::App& app);

}  // namespace passid::cli
