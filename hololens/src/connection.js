// The live server connection: Foxglove WebSocket protocol, token in the URL, reconnects itself.
//
// foxglove-sdk's server speaks the subprotocol "foxglove.sdk.v1"; @foxglove/ws-protocol 0.8
// knows only the older name but takes a WebSocket made by the caller, so we make it.
import { FoxgloveClient } from "@foxglove/ws-protocol";
import { sessionChange } from "./messages.js";

const DELAYS_MS = [250, 500, 1000, 2000, 3000];
const decoder = new TextDecoder();
const encoder = new TextEncoder();

export class LiveConnection {
  /**
   * @param {string} url  ws(s)://host:port/ws?token=...
   * @param {string[]} topics  topics to subscribe to (JSON-encoded channels)
   * @param {string[]} publishTopics  client channels to advertise (JSON)
   * @param {object} handlers  {onMessage(topic, logTimeNs: bigint, value), onStatus(connected, why),
   *   onSession(change: "restarted" | "reset")} (see messages.js sessionChange)
   */
  constructor(url, topics, publishTopics, handlers) {
    this.url = url;
    this.topics = new Set(topics);
    this.publishTopics = publishTopics;
    this.handlers = handlers;
    this.connected = false;
    this.reconnects = 0;
    this.attempt = 0;
    this.sessionId = null;
    this.client = null;
    this.subscriptions = new Map(); // subscription id -> topic
    this.clientChannels = new Map(); // topic -> client channel id
    this.closed = false;
    this.open();
  }

  open() {
    if (this.closed) return;
    let ws;
    try {
      ws = new WebSocket(this.url, ["foxglove.sdk.v1"]);
    } catch (error) {
      this.retry(String(error));
      return;
    }
    const client = new FoxgloveClient({ ws });
    this.client = client;
    this.subscriptions.clear();
    this.clientChannels.clear();
    client.on("open", () => {
      this.connected = true;
      this.attempt = 0;
      for (const topic of this.publishTopics) {
        this.clientChannels.set(topic, client.advertise({ topic, encoding: "json", schemaName: topic }));
      }
      this.handlers.onStatus(true, "connected");
    });
    let sameSocket = false; // this socket brought a serverInfo already
    client.on("serverInfo", (info) => {
      const received = info.sessionId ?? null;
      const change = sessionChange(this.sessionId, received, sameSocket);
      sameSocket = true;
      this.sessionId = received;
      if (change !== null) this.handlers.onSession(change);
    });
    client.on("advertise", (channels) => {
      for (const channel of channels) {
        if (this.topics.has(channel.topic) && channel.encoding === "json") {
          this.subscriptions.set(client.subscribe(channel.id), channel.topic);
        }
      }
    });
    client.on("message", ({ subscriptionId, timestamp, data }) => {
      const topic = this.subscriptions.get(subscriptionId);
      if (topic === undefined) return;
      let value;
      try {
        value = JSON.parse(decoder.decode(data));
      } catch {
        return;
      }
      this.handlers.onMessage(topic, timestamp, value);
    });
    client.on("error", () => {});
    client.on("close", (event) => {
      if (this.client !== client) return;
      this.client = null;
      const was = this.connected;
      this.connected = false;
      const why = event?.code === 1006 && !was ? "refused or unreachable" : `closed (${event?.code ?? "?"})`;
      this.handlers.onStatus(false, why);
      this.retry(why);
    });
  }

  retry() {
    if (this.closed) return;
    const delay = DELAYS_MS[Math.min(this.attempt, DELAYS_MS.length - 1)];
    this.attempt += 1;
    this.reconnects += 1;
    setTimeout(() => this.open(), delay);
  }

  /** Publish a JSON value on one of the advertised client topics (dropped while offline). */
  publish(topic, value) {
    const id = this.clientChannels.get(topic);
    if (!this.connected || this.client === null || id === undefined) return false;
    try {
      this.client.sendMessage(id, encoder.encode(JSON.stringify(value)));
      return true;
    } catch {
      return false;
    }
  }

  close() {
    this.closed = true;
    this.client?.close();
  }
}
