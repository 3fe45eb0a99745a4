// An MQTT client for the vehicle, over libmosquitto (the only file that includes it): connects with
// bounded retries and exponential back-off, reconnects the same way when the broker goes away
// (saying "reconnected" on stderr when it is back), sets the last will afresh for each connection,
// subscribes again and tells its owner (who then announces itself again), publishes at QoS 1.
// Single-threaded: the owner calls loop() between its own work. No type of libmosquitto crosses
// this header.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace amr {

struct MqttError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct BrokerAddress {
  std::string host;
  int port = 1883;
  bool tls = false;  // mqtts://
};
// mqtt://HOST[:PORT] (1883) or mqtts://HOST[:PORT] (8883); throws MqttError naming what is wrong.
BrokerAddress parseBrokerUrl(const std::string& url);

struct MqttOptions {
  std::string client_id;
  std::string username, password;  // empty: none
  std::string cafile;              // TLS: the CA certificate file; mqtts:// or a cafile turns it on
  // The last will: its topic, and its payload made anew before each connection attempt (the
  // first and every reconnection), so that it carries that connection's timestamp and headerId.
  // `retry`: the attempt before this one was never accepted, so its will never reached a broker
  // (the owner keeps that headerId and only stamps the time anew).
  std::string will_topic;
  std::function<std::string(bool retry)> will_payload;
  int keepalive_s = 10;      // the broker sends the will after 1.5 times this without a word
  int connect_attempts = 5;  // the first connection: this many tries, then MqttError
  double first_backoff_s = 0.25, max_backoff_s = 8;  // doubled from the first after each failure
};

class MqttClient {
 public:
  using MessageHandler = std::function<void(const std::string& topic, const std::string& payload)>;
  using ConnectHandler = std::function<void()>;
  // Connects (blocking, with retries and back-off); throws MqttError when every attempt failed.
  MqttClient(const BrokerAddress& broker, const MqttOptions& opt,
             std::vector<std::string> subscriptions, MessageHandler on_message,
             ConnectHandler on_connect);
  ~MqttClient();
  MqttClient(const MqttClient&) = delete;
  MqttClient& operator=(const MqttClient&) = delete;

  // Network traffic for at most timeout_ms; reconnects (back-off) while the broker is away.
  void loop(int timeout_ms);
  // QoS 1; dropped while disconnected (the owner announces its state again on reconnect).
  void publish(const std::string& topic, const std::string& payload, bool retain);
  bool connected() const;
  // A clean disconnect: what was published is flushed first (the will is not sent).
  void disconnect();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace amr
