#include "vehicle/mqtt_client.h"

#include <mosquitto.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

namespace amr {
namespace {

using Clock = std::chrono::steady_clock;

void initLibrary() {
  static const int once = [] { return mosquitto_lib_init(); }();
  (void)once;
}

// What a libmosquitto return code means (a system error: errno's).
std::string reason(int rc) {
  return rc == MOSQ_ERR_ERRNO ? std::strerror(errno) : mosquitto_strerror(rc);
}

}  // namespace

struct MqttClient::Impl {
  BrokerAddress broker;
  MqttOptions opt;
  std::vector<std::string> subscriptions;
  MessageHandler on_message;
  ConnectHandler on_connect;
  mosquitto* m = nullptr;
  bool connected = false, connecting = false, closing = false, lost = false;
  bool will_pending = false;  // a will set for an attempt the broker has not accepted yet
  double backoff_s = 0;
  Clock::time_point next_try;

  void failed(const std::string& why) {
    std::fprintf(stderr, "amrtwin vehicle %s: broker %s:%d: %s; trying again in %.2g s\n",
                 opt.client_id.c_str(), broker.host.c_str(), broker.port, why.c_str(), backoff_s);
    next_try = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(backoff_s));
    backoff_s = std::min(2 * backoff_s, opt.max_backoff_s);
  }
  // The will for the connection about to be made.
  void setWill() {
    if (opt.will_topic.empty()) return;
    const std::string payload = opt.will_payload ? opt.will_payload(will_pending) : "";
    will_pending = true;
    if (mosquitto_will_set(m, opt.will_topic.c_str(), static_cast<int>(payload.size()),
                           payload.data(), 1, true) != MOSQ_ERR_SUCCESS)
      throw MqttError("libmosquitto refused the last will");
  }
};

BrokerAddress parseBrokerUrl(const std::string& url) {
  BrokerAddress b;
  std::string rest;
  if (url.rfind("mqtt://", 0) == 0) {
    rest = url.substr(7);
  } else if (url.rfind("mqtts://", 0) == 0) {
    rest = url.substr(8);
    b.tls = true;
    b.port = 8883;
  } else {
    throw MqttError("--broker '" + url + "': expected mqtt://HOST[:PORT] or mqtts://HOST[:PORT]");
  }
  const std::size_t colon = rest.rfind(':');
  b.host = rest.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string port = rest.substr(colon + 1);
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end != '\0' || p < 1 || p > 65535)
      throw MqttError("--broker '" + url + "': the port '" + port + "' is not in 1..65535");
    b.port = static_cast<int>(p);
  }
  if (b.host.empty() || b.host.find('/') != std::string::npos)
    throw MqttError("--broker '" + url + "': no host name");
  return b;
}

MqttClient::MqttClient(const BrokerAddress& broker, const MqttOptions& opt,
                       std::vector<std::string> subscriptions, MessageHandler on_message,
                       ConnectHandler on_connect)
    : impl_(std::make_unique<Impl>()) {
  initLibrary();
  Impl& s = *impl_;
  s.broker = broker;
  s.opt = opt;
  s.subscriptions = std::move(subscriptions);
  s.on_message = std::move(on_message);
  s.on_connect = std::move(on_connect);
  s.m = mosquitto_new(opt.client_id.c_str(), true, &s);
  if (!s.m) throw MqttError("libmosquitto could not make a client");
  s.setWill();
  if (!opt.username.empty() &&
      mosquitto_username_pw_set(s.m, opt.username.c_str(),
                                opt.password.empty() ? nullptr : opt.password.c_str()) !=
          MOSQ_ERR_SUCCESS)
    throw MqttError("libmosquitto refused the user name");
  if (broker.tls || !opt.cafile.empty()) {
    const int rc = mosquitto_tls_set(s.m, opt.cafile.empty() ? nullptr : opt.cafile.c_str(),
                                     opt.cafile.empty() ? "/etc/ssl/certs" : nullptr, nullptr,
                                     nullptr, nullptr);
    if (rc != MOSQ_ERR_SUCCESS)
      throw MqttError("TLS with the CA file '" + opt.cafile + "': " + mosquitto_strerror(rc));
  }
  mosquitto_connect_callback_set(s.m, [](mosquitto* m, void* self, int rc) {
    Impl& c = *static_cast<Impl*>(self);
    c.connecting = false;
    if (rc != 0) {
      c.failed(std::string("refused: ") + mosquitto_connack_string(rc));
      return;
    }
    c.connected = true;
    c.will_pending = false;
    c.backoff_s = c.opt.first_backoff_s;
    if (c.lost)
      std::fprintf(stderr, "amrtwin vehicle %s: broker %s:%d: reconnected\n",
                   c.opt.client_id.c_str(), c.broker.host.c_str(), c.broker.port);
    c.lost = false;
    for (const std::string& t : c.subscriptions) mosquitto_subscribe(m, nullptr, t.c_str(), 1);
    if (c.on_connect) c.on_connect();
  });
  mosquitto_disconnect_callback_set(s.m, [](mosquitto*, void* self, int rc) {
    Impl& c = *static_cast<Impl*>(self);
    c.connected = false;
    if (!c.closing && rc != 0) {
      c.lost = true;
      c.failed("connection lost");
    }
  });
  mosquitto_message_callback_set(s.m, [](mosquitto*, void* self, const mosquitto_message* msg) {
    Impl& c = *static_cast<Impl*>(self);
    c.on_message(msg->topic, std::string(static_cast<const char*>(msg->payload),
                                         static_cast<std::size_t>(msg->payloadlen)));
  });
  s.backoff_s = opt.first_backoff_s;
  for (int attempt = 1;; ++attempt) {
    const int rc = mosquitto_connect(s.m, broker.host.c_str(), broker.port, opt.keepalive_s);
    if (rc == MOSQ_ERR_SUCCESS) break;
    const std::string why = reason(rc);
    if (attempt >= opt.connect_attempts) {
      mosquitto_destroy(s.m);
      throw MqttError("cannot reach the broker " + broker.host + ":" + std::to_string(broker.port) +
                      " (" + why + ") after " + std::to_string(attempt) + " attempts");
    }
    s.failed(why);
    std::this_thread::sleep_until(s.next_try);
  }
  s.connecting = true;
  // Wait for the broker's answer (CONNACK) so that the first messages go out connected.
  const Clock::time_point give_up = Clock::now() + std::chrono::seconds(opt.keepalive_s);
  while (s.connecting && Clock::now() < give_up) loop(100);
  if (!s.connected) {
    mosquitto_destroy(s.m);
    throw MqttError("the broker " + broker.host + ":" + std::to_string(broker.port) +
                    " did not accept the connection");
  }
}

MqttClient::~MqttClient() {
  if (impl_->m) mosquitto_destroy(impl_->m);
}

bool MqttClient::connected() const { return impl_->connected; }

void MqttClient::loop(int timeout_ms) {
  Impl& s = *impl_;
  if (!s.connected && !s.connecting) {
    if (Clock::now() < s.next_try) {
      std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
      return;
    }
    s.lost = true;
    s.setWill();
    const int rc = mosquitto_reconnect(s.m);
    if (rc != MOSQ_ERR_SUCCESS) {
      s.failed(reason(rc));
      return;
    }
    s.connecting = true;
  }
  const int rc = mosquitto_loop(s.m, timeout_ms, 1);
  if (rc != MOSQ_ERR_SUCCESS && (s.connected || s.connecting)) {
    s.connected = s.connecting = false;
    s.failed(reason(rc));
  }
}

void MqttClient::publish(const std::string& topic, const std::string& payload, bool retain) {
  if (!impl_->connected) return;
  mosquitto_publish(impl_->m, nullptr, topic.c_str(), static_cast<int>(payload.size()),
                    payload.data(), 1, retain);
}

void MqttClient::disconnect() {
  Impl& s = *impl_;
  s.closing = true;
  if (!s.connected) return;
  // Flush what is queued (QoS 1 waits for the broker's PUBACK) for up to a second.
  const Clock::time_point until = Clock::now() + std::chrono::seconds(1);
  while (mosquitto_want_write(s.m) && Clock::now() < until) mosquitto_loop(s.m, 50, 1);
  for (int i = 0; i < 5; ++i) mosquitto_loop(s.m, 20, 1);
  mosquitto_disconnect(s.m);
  mosquitto_loop(s.m, 50, 1);
  s.connected = false;
}

}  // namespace amr
