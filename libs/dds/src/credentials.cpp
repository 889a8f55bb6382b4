#include "credentials.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace trustalloc::dds::detail {
namespace {

template <typename T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Cert = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using Crl = std::unique_ptr<X509_CRL, Deleter<X509_CRL, X509_CRL_free>>;

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw std::runtime_error("DDS Security: " + file + ": " + what);
}

// The last OpenSSL error, for a message.
std::string openssl_error() {
  const unsigned long e = ERR_get_error();
  ERR_clear_error();
  if (e == 0) return "";
  char text[256];
  ERR_error_string_n(e, text, sizeof text);
  return std::string(" (") + text + ")";
}

std::string read_all(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const int e = errno;
    fail(file, e == ENOENT ? "missing" : std::string("cannot be read: ") + std::strerror(e));
  }
  std::ostringstream s;
  s << in.rdbuf();
  if (!in.good() && !in.eof()) fail(file, "cannot be read");
  return s.str();
}

Bio memory(const std::string& text) {
  return Bio(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
}

Cert read_certificate(const std::string& file) {
  const std::string text = read_all(file);
  Cert cert(PEM_read_bio_X509(memory(text).get(), nullptr, nullptr, nullptr));
  if (!cert) fail(file, "not a PEM certificate" + openssl_error());
  return cert;
}

std::string rfc2253(const X509_NAME* name) {
  Bio out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), name, 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

// The certificate must be in its validity period now.
void check_dates(const std::string& file, const X509* cert) {
  if (X509_cmp_current_time(X509_get0_notBefore(cert)) > 0) {
    fail(file, "not valid yet (the certificate's notBefore is in the future)");
  }
  if (X509_cmp_current_time(X509_get0_notAfter(cert)) < 0) {
    Bio out(BIO_new(BIO_s_mem()));
    ASN1_TIME_print(out.get(), X509_get0_notAfter(cert));
    char* data = nullptr;
    const long size = BIO_get_mem_data(out.get(), &data);
    fail(file, "expired on " + std::string(data, static_cast<std::size_t>(size)));
  }
}

// Verifies the S/MIME document `file` against `ca` and returns its text.
std::string verify_signed(const std::string& file, const std::string& ca_file, X509* ca) {
  const std::string text = read_all(file);
  BIO* content = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(memory(text).get(), &content));
  Bio content_owner(content);
  if (!p7) fail(file, "not an S/MIME signed document" + openssl_error());
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    fail(file, "not signed by the permissions CA " + ca_file + openssl_error());
  }
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

// "CN=a, O=b" and "CN=a,O=b" name the same subject.
std::string without_spaces_after_commas(const std::string& s) {
  std::string r;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == ' ' && i > 0 && s[i - 1] == ',') continue;
    r += s[i];
  }
  return r;
}

}  // namespace

CredentialFiles credential_files(const std::string& dir, const std::string& identity) {
  const std::string own = dir + "/" + identity + "/";
  const std::string crl = dir + "/identity_crl.pem";
  return {dir + "/identity_ca.pem",
          dir + "/permissions_ca.pem",
          dir + "/governance.p7s",
          own + "cert.pem",
          own + "key.pem",
          own + "permissions.p7s",
          std::filesystem::exists(crl) ? crl : std::string()};
}

void check_credentials(const CredentialFiles& f) {
  const Cert identity_ca = read_certificate(f.identity_ca);
  check_dates(f.identity_ca, identity_ca.get());
  const Cert permissions_ca = read_certificate(f.permissions_ca);
  check_dates(f.permissions_ca, permissions_ca.get());

  const Cert cert = read_certificate(f.certificate);
  check_dates(f.certificate, cert.get());
  Key ca_key(X509_get_pubkey(identity_ca.get()));
  if (!ca_key || X509_verify(cert.get(), ca_key.get()) != 1) {
    ERR_clear_error();
    fail(f.certificate, "not signed by the identity CA " + f.identity_ca);
  }

  const std::string key_text = read_all(f.private_key);
  Key key(PEM_read_bio_PrivateKey(memory(key_text).get(), nullptr, nullptr, nullptr));
  if (!key)
    fail(f.private_key,
         "not a PEM private key (or one protected by a passphrase)" + openssl_error());
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    ERR_clear_error();
    fail(f.private_key, "does not match the certificate " + f.certificate);
  }

  if (!f.crl.empty()) {
    const std::string text = read_all(f.crl);
    Crl crl(PEM_read_bio_X509_CRL(memory(text).get(), nullptr, nullptr, nullptr));
    if (!crl) fail(f.crl, "not a PEM certificate revocation list" + openssl_error());
    if (X509_CRL_verify(crl.get(), ca_key.get()) != 1) {
      ERR_clear_error();
      fail(f.crl, "not signed by the identity CA " + f.identity_ca);
    }
    X509_REVOKED* revoked = nullptr;
    if (X509_CRL_get0_by_cert(crl.get(), &revoked, cert.get()) == 1) {
      fail(f.certificate, "revoked (listed in " + f.crl +
                              "): issue new credentials with `trustalloc security "
                              "init --only`");
    }
  }
  verify_signed(f.governance, f.permissions_ca, permissions_ca.get());
  const std::string permissions =
      verify_signed(f.permissions, f.permissions_ca, permissions_ca.get());
  const std::string subject = rfc2253(X509_get_subject_name(cert.get()));
  const auto open = permissions.find("<subject_name>");
  const auto close = permissions.find("</subject_name>");
  if (open == std::string::npos || close == std::string::npos || close < open) {
    fail(f.permissions, "no <subject_name> in the grant");
  }
  const std::string granted = permissions.substr(open + 14, close - open - 14);
  if (without_spaces_after_commas(granted) != without_spaces_after_commas(subject)) {
    fail(f.permissions, "grants '" + granted + "', but the certificate " + f.certificate + " is '" +
                            subject + "' (subject names are compared in RFC 2253 order)");
  }
}

}  // namespace trustalloc::dds::detail
