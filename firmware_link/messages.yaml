# The one definition of the messages between the tomato-edge appliance and the arm
# controller. firmware_link/spec.py loads it; the Python codec packs from it, and
# firmware_link/c/tl_messages.h is generated from it (python -m firmware_link.cgen).
# Every integer on the wire is little-endian. Changing anything here except a `doc`
# changes the schema hash carried in HELLO, so a mismatched firmware is caught at once.

protocol_version: 2

# Fixed by the framing in codec.py; listed here so the header is part of the hash.
header:
  - {name: version, type: u8, doc: "protocol_version above"}
  - {name: msg_type, type: u8, doc: "message id, see messages below"}
  - {name: seq, type: u16, doc: "per-sender frame counter, wraps at 65535"}

enums:
  role:
    doc: "Which end of the link sent a HELLO."
    values: {appliance: 1, controller: 2}
  state:
    doc: "Appliance state, carried in STATUS."
    values: {starting: 0, running: 1, degraded: 2, fault: 3, paused: 4}
  command:
    doc: "Commands the controller sends to the appliance."
    values: {pause: 1, resume: 2, request_targets: 3, clear_fault: 4}
  nack_reason:
    doc: "Why a frame was refused."
    values:
      unknown_type: 1
      bad_length: 2
      bad_value: 3
      schema_mismatch: 4
      busy: 5
      not_ready: 6
      unsupported: 7

flags:
  target_flags:
    doc: "Per-target flag bits. Receivers ignore bits they do not know."
    values:
      depth_secondary: 0x0001   # depth is the mask mean D1, not the point's own (paper 2.3.6)
      near_envelope: 0x0002     # within the configured margin of the work envelope
  fault_bits:
    doc: "Appliance fault bits, carried in STATUS. Receivers ignore bits they do not know."
    values:
      camera: 0x00000001
      detector: 0x00000002
      depth: 0x00000004
      link: 0x00000008
      overtemp: 0x00000010
      watchdog: 0x00000020
      config: 0x00000040

structs:
  target:
    doc: "One picking point in the robot base frame."
    fields:
      - {name: x_tenth_mm, type: i32, doc: "x in the robot base frame, 0.1 mm"}
      - {name: y_tenth_mm, type: i32, doc: "y in the robot base frame, 0.1 mm"}
      - {name: z_tenth_mm, type: i32, doc: "z in the robot base frame, 0.1 mm"}
      - {name: score_permille, type: u16, max: 1000, doc: "detector confidence, 0..1000"}
      - {name: flags, type: u16, flags: target_flags, doc: "target_flags bits"}
      # Added in protocol 2, after the version 1 record so every field stays at its
      # natural alignment within the record (track_id at offset 16).
      - {name: track_id, type: u32, doc: "the stem's track across frames; 0 = untracked"}
      - {name: frames_fused, type: u8, doc: "camera frames the point was fused from; 1 for a one-frame point"}

messages:
  - name: hello
    id: 0x01
    direction: both
    doc: >-
      Sent by the appliance until the controller answers with its own HELLO.
      The controller answers every appliance HELLO; the appliance never answers one.
      Its layout is the same in every protocol version, and a HELLO is decoded
      whatever its header version, so a peer built from another spec is named and
      refused (NACK schema_mismatch) rather than ignored as line noise.
    fields:
      - {name: protocol_version, type: u8, doc: "protocol_version of the sender"}
      - {name: role, type: u8, enum: role, doc: "who is speaking"}
      - {name: device_id, type: u16, doc: "configured id of the sender"}
      - {name: schema_hash, type: u32, doc: "CRC-32 of this file's wire-relevant content"}

  - name: targets
    id: 0x02
    direction: to_controller
    doc: >-
      The picking points of one camera frame, newest wins. count 0 means the
      controller must drop every target it holds.
    fields:
      - {name: frame_seq, type: u32, doc: "camera frame sequence number"}
      - {name: t_capture_us, type: u64, doc: "capture time on the appliance clock, us"}
      - {name: count, type: u8, max: 8, doc: "number of target records that follow"}
    array: {name: targets, struct: target, count_field: count, max: 8}

  - name: status
    id: 0x03
    direction: to_controller
    doc: "The appliance heartbeat, sent every heartbeat period and on every state change."
    fields:
      - {name: state, type: u8, enum: state, doc: "appliance state"}
      - {name: fault_bits, type: u32, flags: fault_bits, doc: "fault_bits"}
      - {name: fps_centi, type: u16, doc: "frames per second x 100, saturating"}
      - {name: latency_us, type: u32, doc: "capture-to-publish latency, us, saturating"}
      - {name: heartbeat, type: u16, doc: "increments on every STATUS, wraps"}

  - name: heartbeat
    id: 0x04
    direction: to_appliance
    doc: "The controller heartbeat, sent every heartbeat period."
    fields:
      - {name: counter, type: u16, doc: "increments on every HEARTBEAT, wraps"}
      - {name: uptime_ms, type: u32, doc: "controller uptime, ms, wraps"}

  - name: command
    id: 0x05
    direction: to_appliance
    doc: "A command from the controller; the appliance answers ACK or NACK."
    fields:
      - {name: command, type: u8, enum: command, doc: "what to do"}

  - name: ack
    id: 0x06
    direction: both
    doc: "Accepts one frame: TARGETS on the controller side, COMMAND on the appliance side."
    fields:
      - {name: acked_type, type: u8, doc: "msg_type of the accepted frame"}
      - {name: acked_seq, type: u16, doc: "seq of the accepted frame"}

  - name: nack
    id: 0x07
    direction: both
    doc: "Refuses one frame whose header could be read."
    fields:
      - {name: nacked_type, type: u8, doc: "msg_type of the refused frame"}
      - {name: nacked_seq, type: u16, doc: "seq of the refused frame"}
      - {name: reason, type: u8, enum: nack_reason, doc: "why"}
