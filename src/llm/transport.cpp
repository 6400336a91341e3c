#include "mortar/llm/transport.hpp"

#include <curl/curl.h>

#include <iterator>

#include "mortar/core/json_text.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include "mortar/core/words.hpp"

namespace mortar::llm {

using nlohmann::json;

std::string to_string(HttpReply::Failure f) {
  switch (f) {
    case HttpReply::Failure::kNone: return "none";
    case HttpReply::Failure::kTimeout: return "timeout";
    case HttpReply::Failure::kConnect: return "connect";
    case HttpReply::Failure::kOther: return "other";
  }
  return "other";
}

namespace {

bool is_credential_header(const std::string& name) {
  const std::string n = lower_case(name);
  return n == "authorization" || n == "x-api-key" || n == "api-key" || n == "x-goog-api-key" ||
         n == "proxy-authorization" || n == "cookie";
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

struct CurlGlobal {
  CurlGlobal() { curl_global_init(CURL_GLOBAL_DEFAULT); }
  ~CurlGlobal() { curl_global_cleanup(); }
};

void ensure_curl() {
  static CurlGlobal g;
  (void)g;
}

size_t on_body(char* data, size_t size, size_t n, void* user) {
  static_cast<std::string*>(user)->append(data, size * n);
  return size * n;
}

size_t on_header(char* data, size_t size, size_t n, void* user) {
  auto* reply = static_cast<HttpReply*>(user);
  const std::string line(data, size * n);
  const auto colon = line.find(':');
  if (colon != std::string::npos && lower_case(trim(line.substr(0, colon))) == "retry-after") {
    const std::string v = trim(line.substr(colon + 1));
    char* end = nullptr;
    const double s = std::strtod(v.c_str(), &end);
    if (end != v.c_str() && std::isfinite(s) && s >= 0) reply->retry_after_s = s;
  }
  return size * n;
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s == std::floor(s) ? "%.0f s" : "%.1f s", s);
  return buf;
}

class CurlTransport : public Transport {
 public:
  HttpReply post(const HttpRequest& request) override {
    ensure_curl();
    HttpReply reply;
    CURL* curl = curl_easy_init();
    if (!curl) {
      reply.failure = HttpReply::Failure::kOther;
      reply.error = "could not start an HTTP client";
      return reply;
    }
    curl_slist* headers = nullptr;
    for (const auto& [name, value] : request.headers) {
      headers = curl_slist_append(headers, (name + ": " + value).c_str());
    }
    headers = curl_slist_append(headers, "Expect:");
    char errbuf[CURL_ERROR_SIZE] = {0};
    const long timeout_ms = static_cast<long>(std::max(1.0, request.timeout_s * 1000.0));
    curl_easy_setopt(curl, CURLOPT_URL, request.url.c_str());
    curl_easy_setopt(curl, CURLOPT_POST, 1L);
    curl_easy_setopt(curl, CURLOPT_POSTFIELDS, request.body.c_str());
    curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE, static_cast<long>(request.body.size()));
    curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
    curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, timeout_ms);
    curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, std::min(timeout_ms, 10000L));
    curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, errbuf);
    curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, on_body);
    curl_easy_setopt(curl, CURLOPT_WRITEDATA, &reply.body);
    curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, on_header);
    curl_easy_setopt(curl, CURLOPT_HEADERDATA, &reply);
    curl_easy_setopt(curl, CURLOPT_PROTOCOLS_STR, "http,https");
    curl_easy_setopt(curl, CURLOPT_ACCEPT_ENCODING, "");
    const CURLcode rc = curl_easy_perform(curl);
    if (rc == CURLE_OK) {
      curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &reply.status);
    } else if (rc == CURLE_OPERATION_TIMEDOUT) {
      reply.failure = HttpReply::Failure::kTimeout;
      reply.error = "did not answer within " + seconds_text(request.timeout_s);
    } else if (rc == CURLE_COULDNT_CONNECT || rc == CURLE_COULDNT_RESOLVE_HOST ||
               rc == CURLE_COULDNT_RESOLVE_PROXY) {
      reply.failure = HttpReply::Failure::kConnect;
      reply.error = std::string("could not be reached (") + (errbuf[0] ? errbuf : curl_easy_strerror(rc)) + ")";
    } else {
      reply.failure = HttpReply::Failure::kOther;
      reply.error = std::string("failed: ") + (errbuf[0] ? errbuf : curl_easy_strerror(rc));
    }
    curl_slist_free_all(headers);
    curl_easy_cleanup(curl);
    return reply;
  }
};

}  // namespace

std::shared_ptr<Transport> make_curl_transport() { return std::make_shared<CurlTransport>(); }

bool is_retryable(long status) { return status == 408 || status == 429 || (status >= 500 && status <= 599); }

HttpReply post_with_retries(Transport& transport, const HttpRequest& request, const RetryPolicy& policy) {
  const int max_tries = std::max(1, policy.max_tries);
  double backoff = std::max(0.0, policy.initial_backoff_s);
  HttpReply reply;
  for (int attempt = 1; attempt <= max_tries; ++attempt) {
    reply = transport.post(request);
    reply.tries = attempt;
    if (reply.failure != HttpReply::Failure::kNone || !is_retryable(reply.status) || attempt == max_tries) {
      return reply;
    }
    double wait = reply.retry_after_s ? *reply.retry_after_s : backoff;
    wait = std::min(wait, policy.max_backoff_s);
    if (policy.sleep) {
      policy.sleep(wait);
    } else {
      std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    }
    backoff = std::min(backoff * 2.0, policy.max_backoff_s);
  }
  return reply;
}

std::string redact(std::string text, const std::vector<std::string>& secrets) {
  for (const auto& s : secrets) {
    if (s.empty()) continue;
    for (auto pos = text.find(s); pos != std::string::npos; pos = text.find(s, pos)) {
      text.replace(pos, s.size(), "[redacted]");
      pos += 10;
    }
  }
  // URL parameters that carry keys (?key=…, &api_key=…).
  for (const char* p : {"key=", "api_key=", "apikey=", "access_token="}) {
    const std::string param = p;
    for (auto pos = text.find(param); pos != std::string::npos; pos = text.find(param, pos + 1)) {
      if (pos == 0 || (text[pos - 1] != '?' && text[pos - 1] != '&')) continue;
      const auto start = pos + param.size();
      auto end = start;
      while (end < text.size() && text[end] != '&' && text[end] != '"' && text[end] != ' ' && text[end] != '#') ++end;
      text.replace(start, end - start, "[redacted]");
    }
  }
  return text;
}

json request_to_json(const HttpRequest& request, const std::vector<std::string>& secrets) {
  json headers = json::object();
  for (const auto& [name, value] : request.headers) {
    if (is_credential_header(name)) continue;
    headers[name] = redact(value, secrets);
  }
  json body = json::parse(redact(request.body, secrets), nullptr, false);
  if (body.is_discarded()) body = redact(request.body, secrets);
  return {{"url", redact(request.url, secrets)}, {"headers", headers}, {"timeout_s", request.timeout_s},
          {"body", body}};
}

json reply_to_json(const HttpReply& reply, const std::vector<std::string>& secrets) {
  json j = {{"failure", to_string(reply.failure)}, {"status", reply.status}, {"tries", reply.tries},
            {"body", redact(reply.body, secrets)}};
  if (reply.retry_after_s) j["retry_after_s"] = *reply.retry_after_s;
  if (!reply.error.empty()) j["error"] = redact(reply.error, secrets);
  return j;
}

HttpReply reply_from_json(const json& j) {
  HttpReply r;
  const std::string f = j.value("failure", "none");
  r.failure = f == "timeout" ? HttpReply::Failure::kTimeout
              : f == "connect" ? HttpReply::Failure::kConnect
              : f == "other"   ? HttpReply::Failure::kOther
                               : HttpReply::Failure::kNone;
  r.status = j.value("status", 0L);
  r.tries = j.value("tries", 1);
  if (j.contains("body") && j["body"].is_string()) r.body = j["body"].get<std::string>();
  else if (j.contains("body")) r.body = j["body"].dump();
  if (j.contains("retry_after_s") && j["retry_after_s"].is_number()) r.retry_after_s = j["retry_after_s"].get<double>();
  r.error = j.value("error", "");
  return r;
}

Recorder::Recorder(std::string dir, std::vector<std::string> secrets)
    : dir_(std::move(dir)), secrets_(std::move(secrets)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  // Continue numbering after what is already there.
  for (const auto& e : std::filesystem::directory_iterator(dir_, ec)) {
    const std::string stem = e.path().stem().string();
    if (e.path().extension() == ".json" && !stem.empty() &&
        std::all_of(stem.begin(), stem.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
      next_ = std::max(next_, std::stoi(stem) + 1);
    }
  }
}

bool Recorder::save(const HttpRequest& request, const HttpReply& reply, std::string* error) {
  char name[32];
  std::snprintf(name, sizeof name, "%04d.json", next_++);
  const std::filesystem::path path = std::filesystem::path(dir_) / name;
  const json j = {{"request", request_to_json(request, secrets_)}, {"reply", reply_to_json(reply, secrets_)}};
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) {
    if (error) *error = "could not write the recording " + path.string();
    return false;
  }
  return true;
}

Replayer::Replayer(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir_, ec)) {
    if (e.path().extension() == ".json") files.push_back(e.path());
  }
  if (ec) problems_.push_back("cannot read the recording directory " + dir_ + ": " + ec.message());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    Diagnostics diag;
    const json j = parse_json_text(text, diag).value_or(json());
    if (!diag.empty() || !j.is_object() || !j.contains("request") || !j.contains("reply") ||
        !j["reply"].is_object()) {
      problems_.push_back(f.string() + ": not a recorded exchange");
      continue;
    }
    exchanges_.push_back({j["request"].value("body", json()), reply_from_json(j["reply"]), false});
  }
}

HttpReply Replayer::answer(const HttpRequest& request) {
  json body = json::parse(request.body, nullptr, false);
  for (auto& e : exchanges_) {
    if (!e.used && e.request_body == body) {
      e.used = true;
      return e.reply;
    }
  }
  HttpReply r;
  r.failure = HttpReply::Failure::kOther;
  r.error = "has no recorded answer for this request in " + dir_ +
            " (the conversation, scene or settings differ from the recording)";
  return r;
}

}  // namespace mortar::llm
