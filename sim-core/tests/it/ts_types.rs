//! The TypeScript types of the JSON the core hands the web app are generated from the Rust
//! types (ts-rs), so the two cannot drift: this test renders them and compares the result
//! with the committed `web/src/document/coreTypes.ts`. After changing one of these types:
//!   MNET_WRITE_TS=1 cargo test --release --test it -- ts_types

use std::path::PathBuf;

use sim_core::character::JointKind;
use sim_core::error::Issue;
use sim_core::graph::{
    ActiveController, Catalog, ChannelSpec, CharacterSummary, EditorCatalog, EditorData, FrameDef,
    InputDef, JointSummary, NodeSpec, NodeValue, NoteDef, ParamKind, ParamSpec, PortSpec, PortType,
    PortValue, PrefixSpec, RerouteDef, WatchedPort,
};
use sim_core::mocap::character::{
    BodyBind, BodySummary, BoneBody, Placement, Summary as CharacterFromSummary,
};
use sim_core::mocap::MappedJoint;
use sim_core::physics::{FootContact, Sensors};
use sim_core::sampler::ExposableSpec;
use sim_core::sim::InputValue;
use sim_core::track::TrackProgress;
use ts_rs::{Config, TS};

fn decl<T: TS>(cfg: &Config) -> String {
    format!("export {}\n", T::decl(cfg))
}

fn render() -> String {
    let cfg = Config::new();
    let mut out = String::from(
        "// Generated from sim-core's Rust types by ts-rs (sim-core/tests/it/ts_types.rs): do not\n\
         // edit. Regenerate with: MNET_WRITE_TS=1 cargo test --release --test it -- ts_types\n\n",
    );
    for d in [
        decl::<serde_json::Value>(&cfg),
        decl::<PortType>(&cfg),
        decl::<PortValue>(&cfg),
        decl::<Issue>(&cfg),
        decl::<PortSpec>(&cfg),
        decl::<ParamKind>(&cfg),
        decl::<ParamSpec>(&cfg),
        decl::<NodeSpec>(&cfg),
        decl::<ChannelSpec>(&cfg),
        decl::<PrefixSpec>(&cfg),
        decl::<ExposableSpec>(&cfg),
        decl::<Catalog>(&cfg),
        decl::<JointKind>(&cfg),
        decl::<JointSummary>(&cfg),
        decl::<CharacterSummary>(&cfg),
        decl::<EditorCatalog>(&cfg),
        decl::<WatchedPort>(&cfg),
        decl::<NodeValue>(&cfg),
        decl::<FootContact>(&cfg),
        decl::<Sensors>(&cfg),
        decl::<FrameDef>(&cfg),
        decl::<NoteDef>(&cfg),
        decl::<RerouteDef>(&cfg),
        decl::<EditorData>(&cfg),
        decl::<InputDef>(&cfg),
        decl::<InputValue>(&cfg),
        decl::<ActiveController>(&cfg),
        decl::<MappedJoint>(&cfg),
        decl::<Placement>(&cfg),
        decl::<BoneBody>(&cfg),
        decl::<BodyBind>(&cfg),
        decl::<BodySummary>(&cfg),
        decl::<CharacterFromSummary>(&cfg),
        decl::<TrackProgress>(&cfg),
    ] {
        out.push_str(&d);
        out.push('\n');
    }
    out
}

#[test]
fn the_web_app_types_match_the_core_types() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../web/src/document/coreTypes.ts");
    let want = render();
    if std::env::var_os("MNET_WRITE_TS").is_some() {
        std::fs::write(&path, &want).unwrap();
    }
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        have == want,
        "{} is not what the Rust types say; regenerate it with MNET_WRITE_TS=1 cargo test --release --test it -- ts_types",
        path.display()
    );
}
