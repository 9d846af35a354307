// ROS 2 message definitions for the reference recordings, and the "ros2msg" schema text that
// rosbag2 stores for a type: the type's .msg text first, then every type it depends on,
// recursively, each after "\n" + 80 '=' + "\nMSG: pkg/Name\n" (the name as the field spelt it,
// package-qualified), dependencies of one type in sorted order, each type once (depth first).
// That is the order of rosbag2_cpp's LocalMessageDefinitionSource::get_full_text.
//
// The field lines (types, names, array bounds, default values, order) are those of ROS 2's
// common_interfaces (builtin_interfaces, std_msgs, sensor_msgs, geometry_msgs, tf2_msgs); the
// .msg files' comments are left out, which a decoder ignores.

import { parse as parseMessageDefinition } from "@foxglove/rosmsg";
import { MessageReader, MessageWriter } from "@foxglove/rosmsg2-serialization";

export const MSG_TEXT = {
  "builtin_interfaces/msg/Time": "int32 sec\nuint32 nanosec\n",
  "std_msgs/msg/Header": "builtin_interfaces/Time stamp\nstring frame_id\n",
  "sensor_msgs/msg/Image":
    "std_msgs/Header header\n" +
    "uint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\nuint8[] data\n",
  "sensor_msgs/msg/CompressedImage": "std_msgs/Header header\nstring format\nuint8[] data\n",
  "sensor_msgs/msg/RegionOfInterest":
    "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n",
  "sensor_msgs/msg/CameraInfo":
    "std_msgs/Header header\n" +
    "uint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\n" +
    "float64[9] k\nfloat64[9] r\nfloat64[12] p\n" +
    "uint32 binning_x\nuint32 binning_y\nRegionOfInterest roi\n",
  "geometry_msgs/msg/Vector3": "float64 x\nfloat64 y\nfloat64 z\n",
  "geometry_msgs/msg/Quaternion": "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n",
  "geometry_msgs/msg/Transform": "Vector3 translation\nQuaternion rotation\n",
  "geometry_msgs/msg/TransformStamped":
    "std_msgs/Header header\nstring child_frame_id\nTransform transform\n",
  "tf2_msgs/msg/TFMessage": "geometry_msgs/TransformStamped[] transforms\n",
};

const PRIMITIVES = new Set([
  "bool", "byte", "char", "float32", "float64", "int8", "uint8",
  "int16", "uint16", "int32", "uint32", "int64", "uint64", "string",
]);

// "pkg/Name" or "pkg/msg/Name" -> "pkg/msg/Name"
function fileKey(type) {
  const parts = type.split("/");
  if (parts.length === 2) return `${parts[0]}/msg/${parts[1]}`;
  if (parts.length === 3) return type;
  throw new Error(`not a package-qualified ROS type name: '${type}'`);
}

// The field types a .msg text names, package-qualified, sorted (std::set order), no duplicates.
function dependencies(text, pkg) {
  const deps = new Set();
  const re = /(?:^|\n)\s*([a-zA-Z0-9_/]+)(?:\[[^\]]*\])?\s+/g;
  for (const m of text.matchAll(re)) {
    const type = m[1];
    if (PRIMITIVES.has(type)) continue;
    deps.add(type.includes("/") ? type : `${pkg}/${type}`);
  }
  return [...deps].sort((a, b) => (a < b ? -1 : a > b ? 1 : 0));
}

const DELIMITER = "=".repeat(80) + "\n";

// The complete ros2msg schema text of a type, as rosbag2 writes it.
export function fullDefinition(rootType, texts = MSG_TEXT) {
  const seen = new Set();
  const visit = (type, depth) => {
    if (depth <= 0) throw new Error(`definition of ${rootType} nests too deeply`);
    const key = fileKey(type);
    const text = texts[key];
    if (text === undefined) throw new Error(`no definition for ${type}`);
    let out = text;
    for (const dep of dependencies(text, key.split("/")[0])) {
      if (seen.has(dep)) continue;
      seen.add(dep);
      out += "\n" + DELIMITER + "MSG: " + dep + "\n" + visit(dep, depth - 1);
    }
    return out;
  };
  return visit(rootType, 50);
}

export function parseRos2msg(schemaText) {
  return parseMessageDefinition(schemaText, { ros2: true });
}

export function makeReader(schemaText) {
  return new MessageReader(parseRos2msg(schemaText));
}

export function makeWriter(schemaText) {
  return new MessageWriter(parseRos2msg(schemaText));
}

// @foxglove/rosmsg2-serialization 2.x decodes builtin_interfaces/Time and Duration as
// {sec, nsec} (the ROS 1 names); ROS 2's fields are sec and nanosec. This renames them back,
// everywhere in a decoded message, so that the summaries read like ROS 2 messages.
export function ros2TimeNames(value) {
  if (value === null || typeof value !== "object" || ArrayBuffer.isView(value)) return value;
  if (Array.isArray(value)) return value.map(ros2TimeNames);
  const keys = Object.keys(value);
  if (keys.length === 2 && keys[0] === "sec" && keys[1] === "nsec") {
    return { sec: value.sec, nanosec: value.nsec };
  }
  const out = {};
  for (const k of keys) out[k] = ros2TimeNames(value[k]);
  return out;
}
