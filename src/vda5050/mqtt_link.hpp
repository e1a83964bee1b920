#pragma once
// A Link over MQTT 3.1.1 through Eclipse Paho C++ (Debian's libpaho-mqttpp-dev): connects to
// a broker URI ("mqtt://127.0.0.1:1883" or "tcp://..."), reconnects on its own after a loss
// (1 s to 8 s between tries) and subscribes again to everything it was subscribed to. What is
// published while the connection is down is buffered and sent when it is back. Messages
// arrive on Paho's thread and are queued for take().
#include <memory>
#include <string>
#include <vector>

#include "vda5050/link.hpp"

namespace agvroute::vda5050 {

struct MqttOptions {
  std::string broker;     // mqtt://host:port or tcp://host:port
  std::string client_id;  // unique per broker
  const LastWill* will = nullptr;
  int connect_timeout_s = 5;
};

// Connects (waits up to connect_timeout_s); InputError naming --broker when that fails.
std::unique_ptr<Link> connect_mqtt(const MqttOptions& options);
// Several connections at once (each waits for the broker's answer; in parallel that is quick).
std::vector<std::unique_ptr<Link>> connect_mqtt_all(const std::vector<MqttOptions>& options);

// "mqtt://h:p" -> "tcp://h:p"; InputError naming --broker for anything but mqtt:// or tcp://.
std::string paho_uri(const std::string& broker);

}  // namespace agvroute::vda5050
