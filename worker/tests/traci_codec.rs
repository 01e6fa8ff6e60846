//! TraCI framing and values, checked byte for byte against the protocol
//! description ("TraCI/Protocol", "TraCI/Control-related commands", "TraCI/
//! Object Variable Subscription") and against an answer recorded from SUMO
//! 1.28; plus random and truncated input, which must yield errors, never
//! panics.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use worker::sumo::codec::{
    decode_answers, decode_message, encode_command, id, Answer, AnswerError, Expect, Reader,
    Request, Value,
};

fn hex(s: &str) -> Vec<u8> {
    s.split_whitespace()
        .map(|b| u8::from_str_radix(b, 16).unwrap())
        .collect()
}

#[test]
fn simulation_step_request_is_framed_as_documented() {
    // Message length 14 = 4 + command (length 10, id 0x02, double 0.0).
    let mut r = Request::new();
    r.simulation_step(0.0);
    assert_eq!(
        r.to_message(),
        hex("00 00 00 0e 0a 02 00 00 00 00 00 00 00 00")
    );
}

#[test]
fn get_variable_request_is_framed_as_documented() {
    // getTime: command 0xab, variable 0x66, object "" (int 0).
    let mut r = Request::new();
    r.get_var(id::CMD_GET_SIM_VARIABLE, id::VAR_TIME, "");
    assert_eq!(r.to_message(), hex("00 00 00 0b 07 ab 66 00 00 00 00"));
}

#[test]
fn subscription_request_carries_interval_object_and_variables() {
    let mut r = Request::new();
    r.subscribe(0xd0, 0.0, 100.0, "d0", &[0x17, 0x11]);
    let m = r.to_message();
    // 4 + (1 length + 1 id + 8 + 8 + 4 + 2 + 1 + 2) = 31.
    assert_eq!(m.len(), 31);
    assert_eq!(&m[..6], &hex("00 00 00 1f 1b d0")[..]);
    assert_eq!(&m[6..14], &0.0f64.to_be_bytes());
    assert_eq!(&m[14..22], &100.0f64.to_be_bytes());
    assert_eq!(&m[22..], &hex("00 00 00 02 64 30 02 17 11")[..]);
}

#[test]
fn long_commands_use_the_extended_length_form() {
    let content = vec![7u8; 300];
    let mut out = Vec::new();
    encode_command(&mut out, 0xc2, &content);
    // 0, then the int length 1 + 4 + 1 + 300 = 306, then the id.
    assert_eq!(&out[..6], &hex("00 00 00 01 32 c2")[..]);
    assert_eq!(out.len(), 306);
    let mut r = Reader::new(&out);
    let cmd = r.command().unwrap();
    assert_eq!(cmd.id, 0xc2);
    assert_eq!(cmd.content, &content[..]);
    assert_eq!(cmd.content_offset, 6);
    assert!(r.is_empty());

    // At the boundary: 253 bytes of content fit the short form (255).
    let mut out = Vec::new();
    encode_command(&mut out, 0x01, &[0u8; 253]);
    assert_eq!(out[0], 255);
    let mut out = Vec::new();
    encode_command(&mut out, 0x01, &[0u8; 254]);
    assert_eq!(&out[..5], &hex("00 00 00 01 04")[..]);
}

#[test]
fn typed_values_round_trip_with_documented_tags() {
    let v = Value::Compound(vec![
        Value::Int(2),
        Value::String("veh".into()),
        Value::Double(5.0),
        Value::StringList(vec!["a".into(), "bc".into()]),
        Value::DoubleList(vec![1.5, -2.0]),
        Value::UByte(200),
        Value::Byte(-3),
        Value::Compound(vec![Value::Color([1, 2, 3, 4])]),
        Value::Position2D(1.0, 2.0),
        Value::Polygon(vec![(0.0, 0.0), (1.0, 1.0)]),
        Value::Roadmap("e_0".into(), 3.5, 1),
    ]);
    let mut out = Vec::new();
    v.encode(&mut out);
    // Compound: tag 0x0F, int item count, then typed items.
    assert_eq!(&out[..10], &hex("0f 00 00 00 0b 09 00 00 00 02")[..]);
    // String: tag 0x0C, int length, bytes.
    assert_eq!(&out[10..18], &hex("0c 00 00 00 03 76 65 68")[..]);
    let mut r = Reader::new(&out);
    assert_eq!(r.value().unwrap(), v);
    assert!(r.is_empty());

    // A long polygon uses the extended count.
    let long = Value::Polygon((0..300).map(|i| (i as f64, 0.0)).collect());
    let mut out = Vec::new();
    long.encode(&mut out);
    assert_eq!(&out[..6], &hex("06 00 00 00 01 2c")[..]);
    assert_eq!(Reader::new(&out).value().unwrap(), long);
}

#[test]
fn error_status_is_refused_with_sumos_description() {
    let msg = "Induction loop 'x' is not known";
    let mut status = vec![0xff];
    worker::sumo::codec::put_string(&mut status, msg);
    let mut body = Vec::new();
    encode_command(&mut body, 0xd0, &status);
    let err = decode_answers(&body, &[(0xd0, Expect::Subscribe { has_vars: true })]).unwrap_err();
    match err {
        AnswerError::Refused(s) => {
            assert_eq!(s.command, 0xd0);
            assert_eq!(s.description, msg);
            assert!(AnswerError::Refused(s).to_string().contains("is not known"));
        }
        other => panic!("expected a refusal, got {other:?}"),
    }
}

/// A simulation step answer as SUMO 1.28 sent it (one loop with one vehicle,
/// one traffic light, simulation time and departures).
const RECORDED_STEP: &str = "07 02 00 00 00 00 00 00 00 00 03 \
    00 00 00 00 65 e0 00 00 00 02 64 30 03 17 00 0f 00 00 00 06 09 00 00 00 01 \
    0c 00 00 00 02 32 32 0b 40 14 00 00 00 00 00 00 0b 40 41 fd 6d 12 cf a0 d1 \
    0b 40 42 30 52 4e 27 e2 5b 0c 00 00 00 0f 44 45 46 41 55 4c 54 5f 56 45 48 54 59 50 45 \
    11 00 0b bf f0 00 00 00 00 00 00 13 00 0b 00 00 00 00 00 00 00 00 \
    00 00 00 00 2a e2 00 00 00 02 42 31 03 28 00 09 00 00 00 00 2d 00 0b 40 45 00 00 00 00 00 00 \
    24 00 0b 40 45 00 00 00 00 00 00 \
    00 00 00 00 1d eb 00 00 00 00 02 66 00 0b 40 42 60 00 00 00 00 00 73 00 09 00 00 00 02";

#[test]
fn decodes_a_recorded_step_answer() {
    let body = hex(RECORDED_STEP);
    let answers = decode_answers(&body, &[(id::CMD_SIMSTEP, Expect::Step)]).unwrap();
    let [Answer::Step(subs)] = answers.as_slice() else {
        panic!("{answers:?}")
    };
    assert_eq!(subs.len(), 3);
    let det = &subs[0];
    assert_eq!((det.response, det.object_id.as_str()), (0xe0, "d0"));
    let Some(Value::Compound(items)) = det.var(id::LAST_STEP_VEHICLE_DATA) else {
        panic!("{det:?}")
    };
    assert_eq!(items[0], Value::Int(1));
    assert_eq!(items[1], Value::String("22".into()));
    assert_eq!(items[4], Value::Double(36.37751175830336));
    assert_eq!(
        det.var(id::LAST_STEP_MEAN_SPEED),
        Some(&Value::Double(-1.0))
    );
    let tl = &subs[1];
    assert_eq!(tl.object_id, "B1");
    assert_eq!(tl.var(id::TL_CURRENT_PHASE), Some(&Value::Int(0)));
    assert_eq!(tl.var(id::TL_NEXT_SWITCH), Some(&Value::Double(42.0)));
    let sim = &subs[2];
    assert_eq!(sim.var(id::VAR_TIME), Some(&Value::Double(36.75)));
    assert_eq!(
        sim.var(id::VAR_DEPARTED_VEHICLES_NUMBER),
        Some(&Value::Int(2))
    );
}

#[test]
fn a_status_for_the_wrong_command_is_a_framing_error() {
    let body = hex(RECORDED_STEP);
    let err = decode_answers(&body, &[(id::CMD_SETORDER, Expect::Status)]).unwrap_err();
    assert!(matches!(err, AnswerError::Framing(_)), "{err:?}");
    // Trailing bytes after the expected answers are an error too.
    let mut body = Vec::new();
    let mut status = vec![0u8];
    worker::sumo::codec::put_string(&mut status, "");
    encode_command(&mut body, 0x03, &status);
    body.push(0x42);
    let err = decode_answers(&body, &[(0x03, Expect::Status)]).unwrap_err();
    assert!(err.to_string().contains("unexpected bytes"), "{err}");
}

#[test]
fn every_truncation_of_a_real_answer_is_an_error() {
    let body = hex(RECORDED_STEP);
    for n in 0..body.len() {
        let r = decode_answers(&body[..n], &[(id::CMD_SIMSTEP, Expect::Step)]);
        assert!(r.is_err(), "a step answer cut at {n} bytes decoded");
    }
    let mut msg = (body.len() as u32 + 4).to_be_bytes().to_vec();
    msg.extend_from_slice(&body);
    assert!(
        decode_message(&msg).is_err(),
        "the step count is no command"
    );
    assert!(decode_message(&msg[..3]).is_err());
    assert!(decode_message(&msg[..msg.len() - 1]).is_err());
}

#[test]
fn random_and_mutated_bytes_never_panic() {
    let mut rng = ChaCha8Rng::seed_from_u64(0x7ac1);
    let recorded = hex(RECORDED_STEP);
    let expects = [
        (id::CMD_SIMSTEP, Expect::Step),
        (id::CMD_GETVERSION, Expect::Version),
        (id::CMD_GET_SIM_VARIABLE, Expect::Get),
        (0xd0, Expect::Subscribe { has_vars: true }),
    ];
    let mut decoded = 0;
    for i in 0..20_000 {
        let bytes: Vec<u8> = if i % 2 == 0 {
            let n = rng.gen_range(0..64);
            (0..n).map(|_| rng.gen()).collect()
        } else {
            // A real answer with a few bytes flipped: reaches deeper code.
            let mut b = recorded.clone();
            for _ in 0..rng.gen_range(1..4) {
                let k = rng.gen_range(0..b.len());
                b[k] = rng.gen();
            }
            b.truncate(rng.gen_range(0..=b.len()));
            b
        };
        let e = expects[i % expects.len()];
        if decode_answers(&bytes, &[e]).is_ok() {
            decoded += 1;
        }
        let _ = decode_message(&bytes);
        let mut r = Reader::new(&bytes);
        while r.value().is_ok() {}
    }
    // Some mutations hit only values, so a few decode; most must not.
    assert!(decoded < 20_000 / 2, "{decoded} random inputs decoded");
}

#[test]
fn deep_nesting_and_huge_counts_are_rejected_without_allocating() {
    // 100 nested compounds of one item each.
    let mut deep = Vec::new();
    for _ in 0..100 {
        deep.extend(hex("0f 00 00 00 01"));
    }
    deep.extend(hex("09 00 00 00 01"));
    let err = Reader::new(&deep).value().unwrap_err();
    assert!(err.message.contains("nested deeper"), "{err}");

    // A string list claiming two billion entries in a few bytes.
    let huge = hex("0e 7f ff ff ff 00 00 00 00");
    let err = Reader::new(&huge).value().unwrap_err();
    assert!(err.message.contains("needs at least"), "{err}");
    assert_eq!(err.offset, 1);
}
