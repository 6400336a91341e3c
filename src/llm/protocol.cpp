#include "mortar/llm/protocol.hpp"

#include <algorithm>

#include "mortar/core/json_text.hpp"
#include "mortar/core/utf8.hpp"

namespace mortar::llm {

using nlohmann::json;

std::string to_string(Provider p) {
  switch (p) {
    case Provider::kOpenAi: return "openai";
    case Provider::kAnthropic: return "anthropic";
    case Provider::kOllama: return "ollama";
  }
  return "openai";
}

std::optional<Provider> provider_from_string(std::string_view s) {
  if (s == "openai" || s == "openai-compatible" || s.empty()) return Provider::kOpenAi;
  if (s == "anthropic") return Provider::kAnthropic;
  if (s == "ollama") return Provider::kOllama;
  return std::nullopt;
}

namespace {

std::string strip_slash(std::string_view base) {
  std::string b(base);
  while (!b.empty() && b.back() == '/') b.pop_back();
  return b;
}

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

// Some models wrap JSON in a Markdown fence even when asked not to; take what is inside.
std::string unfence(std::string text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return text;
  if (text.compare(first, 3, "```") != 0) return text;
  auto nl = text.find('\n', first);
  auto close = text.rfind("```");
  if (nl == std::string::npos || close == std::string::npos || close <= nl) return text;
  return text.substr(nl + 1, close - nl - 1);
}

Expected<json> parse_content(const json& content, const char* where) {
  if (content.is_object()) return content;  // some servers hand back parsed JSON
  if (!content.is_string()) {
    return Error(ErrorCode::kBadInput, std::string("the reply has no text in ") + where);
  }
  const std::string text = unfence(content.get<std::string>());
  Diagnostics diag;
  auto j = parse_json_text(text, diag);
  if (!j) {
    std::string head = utf8_shorten(text, 120, "");
    std::replace_if(head.begin(), head.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    return Error(ErrorCode::kBadInput, "the reply " + diag.joined() + " (it begins: \"" + head + "\")");
  }
  return std::move(*j);
}

// Ollama keeps only the last num_ctx tokens of a prompt (2,048 to 4,096 by default), cutting
// the schema at its start without a word: ask for a window that holds this prompt and the
// reply. Characters / 3 overestimates tokens for English and JSON, which is the safe side.
int ollama_context(const ChatRequest& chat) {
  std::size_t chars = chat.system.size();
  for (const auto& m : chat.messages) chars += m.content.size();
  const std::size_t need = chars / 3 + static_cast<std::size_t>(std::max(chat.max_tokens, 0)) + 256;
  std::size_t ctx = 8192;
  while (ctx < need) ctx *= 2;
  return static_cast<int>(ctx);
}

}  // namespace

std::string endpoint(Provider p, std::string_view base_url) {
  const std::string b = strip_slash(base_url);
  switch (p) {
    case Provider::kOpenAi:
      return ends_with(b, "/chat/completions") ? b : b + "/chat/completions";
    case Provider::kOllama:
      return ends_with(b, "/api/chat") ? b : b + "/api/chat";
    case Provider::kAnthropic:
      if (ends_with(b, "/messages")) return b;
      return ends_with(b, "/v1") ? b + "/messages" : b + "/v1/messages";
  }
  return b;
}

HttpRequest make_http_request(Provider p, std::string_view base_url, const std::string& api_key,
                              const ChatRequest& chat, double timeout_s) {
  HttpRequest r;
  r.url = endpoint(p, base_url);
  r.timeout_s = timeout_s;
  r.headers.push_back({"Content-Type", "application/json"});
  r.headers.push_back({"Accept", "application/json"});
  json messages = json::array();
  for (const auto& m : chat.messages) messages.push_back({{"role", m.role}, {"content", m.content}});
  json body;
  switch (p) {
    case Provider::kOpenAi: {
      json all = json::array({{{"role", "system"}, {"content", chat.system}}});
      for (auto& m : messages) all.push_back(m);
      body = {{"model", chat.model},
              {"temperature", chat.temperature},
              {"max_tokens", chat.max_tokens},
              {"messages", all},
              {"response_format",
               {{"type", "json_schema"},
                {"json_schema", {{"name", kReplyName}, {"schema", chat.reply_schema}, {"strict", false}}}}}};
      if (!api_key.empty()) r.headers.push_back({"Authorization", "Bearer " + api_key});
      break;
    }
    case Provider::kOllama: {
      json all = json::array({{{"role", "system"}, {"content", chat.system}}});
      for (auto& m : messages) all.push_back(m);
      body = {{"model", chat.model},
              {"stream", false},
              {"messages", all},
              {"format", chat.reply_schema},
              {"options",
               {{"temperature", chat.temperature}, {"num_predict", chat.max_tokens}, {"num_ctx", ollama_context(chat)}}}};
      if (!api_key.empty()) r.headers.push_back({"Authorization", "Bearer " + api_key});
      break;
    }
    case Provider::kAnthropic: {
      body = {{"model", chat.model},
              {"max_tokens", chat.max_tokens},
              {"temperature", chat.temperature},
              {"system", chat.system},
              {"messages", messages},
              {"tools", json::array({{{"name", kReplyName},
                                      {"description", "Give mortar's answer to the user's instruction: a primitive "
                                                      "program, one clarification question, or a rejection."},
                                      {"input_schema", chat.reply_schema}}})},
              {"tool_choice", {{"type", "tool"}, {"name", kReplyName}}}};
      r.headers.push_back({"anthropic-version", kAnthropicVersion});
      if (!api_key.empty()) r.headers.push_back({"x-api-key", api_key});
      break;
    }
  }
  r.body = body.dump();
  return r;
}

Expected<json> extract_reply(Provider p, const std::string& body) {
  Diagnostics diag;
  const json j = parse_json_text(body, diag).value_or(json());
  if (!diag.empty() || !j.is_object()) {
    return Error(ErrorCode::kBadInput, "the server's answer is not a JSON object");
  }
  switch (p) {
    case Provider::kOpenAi: {
      if (!j.contains("choices") || !j["choices"].is_array() || j["choices"].empty() ||
          !j["choices"][0].is_object() || !j["choices"][0].contains("message") ||
          !j["choices"][0]["message"].is_object()) {
        return Error(ErrorCode::kBadInput, "the answer has no choices[0].message");
      }
      const json& msg = j["choices"][0]["message"];
      if (msg.contains("refusal") && msg["refusal"].is_string() && !msg["refusal"].get<std::string>().empty()) {
        return Error(ErrorCode::kBadInput, "the model refused: " + utf8_shorten(msg["refusal"].get<std::string>(), 200));
      }
      return parse_content(msg.contains("content") ? msg["content"] : json(), "choices[0].message.content");
    }
    case Provider::kOllama: {
      if (!j.contains("message") || !j["message"].is_object()) {
        return Error(ErrorCode::kBadInput, "the answer has no message");
      }
      return parse_content(j["message"].contains("content") ? j["message"]["content"] : json(), "message.content");
    }
    case Provider::kAnthropic: {
      if (!j.contains("content") || !j["content"].is_array()) {
        return Error(ErrorCode::kBadInput, "the answer has no content blocks");
      }
      for (const auto& block : j["content"]) {
        if (block.is_object() && block.value("type", "") == "tool_use" && block.value("name", "") == kReplyName) {
          if (!block.contains("input") || !block["input"].is_object()) {
            return Error(ErrorCode::kBadInput, "the tool call has no input object");
          }
          return block["input"];
        }
      }
      // No tool call: perhaps the JSON came as text.
      for (const auto& block : j["content"]) {
        if (block.is_object() && block.value("type", "") == "text" && block.contains("text")) {
          return parse_content(block["text"], "content[].text");
        }
      }
      return Error(ErrorCode::kBadInput, std::string("the answer has no call of the tool ") + kReplyName);
    }
  }
  return Error(ErrorCode::kInternal, "unknown provider");
}

std::string error_text(const std::string& body) {
  Diagnostics diag;
  const auto parsed = parse_json_text(body, diag);
  if (!parsed) return "";
  const json& j = *parsed;
  if (j.is_object() && j.contains("error")) {
    const json& e = j["error"];
    if (e.is_string()) return utf8_shorten(e.get<std::string>(), 300);
    if (e.is_object() && e.contains("message") && e["message"].is_string()) {
      return utf8_shorten(e["message"].get<std::string>(), 300);
    }
  }
  return "";
}

}  // namespace mortar::llm
