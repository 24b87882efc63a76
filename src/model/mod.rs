//! The robot model: assemblies of modules, the chain notation, validation against the
//! catalog and forward kinematics. Pure: no HTTP, no SQL.

pub mod kinematics;
pub mod notation;
pub mod random;
pub mod robot;

pub use kinematics::Kinematics;
pub use notation::{
    Assembly, AssemblyModule, MAX_MODULES, Mount, ParseError, Parsed, parse, parse_at_most,
};
pub use robot::{AssemblyError, Catalog, Robot, RobotModule};

impl From<crate::catalog::DefaultCatalog> for Catalog {
    fn from(c: crate::catalog::DefaultCatalog) -> Self {
        Catalog::new(c.module_types, c.interface_sizes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catalog::DefaultCatalog;

    fn catalog() -> Catalog {
        DefaultCatalog::load().unwrap().into()
    }

    fn robot(chain: &str) -> Result<Robot, Vec<AssemblyError>> {
        Robot::from_assembly(&parse(chain).unwrap().assembly, &catalog())
    }

    #[test]
    fn the_papers_robots_are_valid_and_print_canonically() {
        for (chain, canonical) in [
            ("I-T0-T0-A-i0-t180-g90", "I-T0-T0-A0-i0-t180-g90"),
            (
                "G'-I0-T'0-L0-T'90-T180-I'0-G0",
                "G'-I0-T'0-L0-T'90-T180-I'0-G0",
            ),
            (
                "G'-I0-T'0-T'180-L'(-90)-T0-I'0-G0",
                "G'-I0-T'0-T'180-L'(-90)-T0-I'0-G0",
            ),
            ("I-T'0-T'0-A0-t0-i0-g0", "I-T'0-T'0-A0-t0-i0-g0"),
            ("I-T'0-T0-A0-i0-t0-g0", "I-T'0-T0-A0-i0-t0-g0"),
        ] {
            let robot = robot(chain).unwrap_or_else(|e| panic!("{chain}: {e:?}"));
            assert_eq!(robot.chain(), canonical);
        }
    }

    #[test]
    fn invalid_assemblies_say_which_module_and_why() {
        let cases = [
            ("I-Q0", 1, "unknown module type"),
            ("I-T45", 1, "connection angle 45"),
            ("I-t0", 1, "needs an adapter"),
            ("I-A0-T0", 2, "needs an adapter"),
            ("I-G0-T0", 2, "tool module"),
            ("I-T0-G'0", 2, "only be the base"),
        ];
        for (chain, module, words) in cases {
            let errors = robot(chain).unwrap_err();
            assert_eq!(errors[0].module, module, "{chain}: {errors:?}");
            assert!(errors[0].message.contains(words), "{chain}: {errors:?}");
        }
        let errors = robot("I-T0[output:T0][output:T0]").unwrap_err();
        assert!(errors[0].message.contains("already used"), "{errors:?}");
        let errors = robot("I-T0[T0][T0]").unwrap_err();
        assert!(errors[0].message.contains("already used"), "{errors:?}");
        let errors = robot("I-T0[nope:T0]").unwrap_err();
        assert!(errors[0].message.contains("no port `nope`"), "{errors:?}");
    }

    #[test]
    fn connected_interfaces_meet_face_to_face() {
        let robot = robot("G'-I0-T'0-T'180-L'(-90)-T0-I'0-G0").unwrap();
        let angles: Vec<f64> = (0..robot.modules.len())
            .map(|i| 0.3 * i as f64 - 0.7)
            .collect();
        let k = robot.forward(&angles);
        for (i, m) in robot.modules.iter().enumerate().skip(1) {
            let mount = m.mount.as_ref().unwrap();
            let port = robot.port_pose(&k, mount.parent, &mount.port).unwrap();
            let attach = robot.attach_pose(&k, i).unwrap();
            let expected = port * kinematics::connection_rotation(mount.angle);
            assert!((attach.translation.vector - expected.translation.vector).norm() < 1e-12);
            assert!(
                attach.rotation.angle_to(&expected.rotation) < 1e-9,
                "module {i}"
            );
        }
        // The base's attach frame is the base frame.
        let base = robot.attach_pose(&k, 0).unwrap();
        assert!(base.translation.vector.norm() < 1e-12 && base.rotation.angle() < 1e-9);
    }

    #[test]
    fn a_straight_chain_stacks_along_the_base_z_axis() {
        // I-L0-L0 at zero angles: every module continues along +z of the base frame.
        let robot = robot("I-L0-L0").unwrap();
        let k = robot.forward(&[0.0; 3]);
        let tip = robot.port_pose(&k, 2, "output").unwrap();
        let c = DefaultCatalog::load().unwrap();
        let height = |code: &str| {
            let t = c.module_types.iter().find(|t| t.code == code).unwrap();
            t.input.origin.xyz[1] - t.outputs[0].origin.xyz[1]
        };
        let expected = height("I") + 2.0 * height("L");
        assert!(
            (tip.translation.vector - nalgebra::Vector3::new(0.0, 0.0, expected)).norm() < 1e-9,
            "{tip}"
        );
        assert!((tip.rotation * nalgebra::Vector3::z() - nalgebra::Vector3::z()).norm() < 1e-9);
    }

    #[test]
    fn an_inverted_joint_turns_the_same_way_as_seen_from_its_motor() {
        // The output link of an upright module and the input link of an inverted one move by the
        // same relative rotation for the same θ.
        let up = robot("L-T0-L0").unwrap();
        let inv = robot("L-T'0-L0").unwrap();
        let theta = 0.4;
        let ku = up.forward(&[0.0, theta, 0.0]);
        let ki = inv.forward(&[0.0, theta, 0.0]);
        let rel_up = ku.link(1, "input").unwrap().inverse() * ku.link(1, "output").unwrap();
        let rel_inv = ki.link(1, "input").unwrap().inverse() * ki.link(1, "output").unwrap();
        assert!(rel_up.rotation.angle_to(&rel_inv.rotation) < 1e-12);
        assert!((rel_up.rotation.angle() - theta).abs() < 1e-12);
    }

    mod properties {
        use super::*;
        use crate::catalog::ModuleKind;
        use proptest::prelude::*;

        /// Depth-first order with children in index order: the order the notation writes.
        fn preorder(modules: Vec<AssemblyModule>) -> Assembly {
            let children = |p: usize, ms: &[AssemblyModule]| -> Vec<usize> {
                (0..ms.len())
                    .filter(|i| ms[*i].mount.as_ref().is_some_and(|m| m.parent == p))
                    .collect()
            };
            let mut order = Vec::new();
            let mut stack = vec![0];
            while let Some(i) = stack.pop() {
                order.push(i);
                stack.extend(children(i, &modules).into_iter().rev());
            }
            let mut new_index = vec![0; modules.len()];
            for (new, old) in order.iter().enumerate() {
                new_index[*old] = new;
            }
            let modules = order
                .iter()
                .map(|old| {
                    let mut m = modules[*old].clone();
                    if let Some(mount) = &mut m.mount {
                        mount.parent = new_index[mount.parent];
                    }
                    m
                })
                .collect();
            Assembly { modules }
        }

        fn any_module()
        -> impl Strategy<Value = (String, bool, Option<String>, Option<String>, i32, usize)>
        {
            (
                prop::sample::select(vec!["T", "t", "I", "i", "G", "A", "Hub", "x_y"])
                    .prop_map(String::from),
                any::<bool>(),
                prop::option::of("[A-Za-z0-9._-]{1,8}"),
                prop::option::of(
                    prop::sample::select(vec!["output", "side", "a1"]).prop_map(String::from),
                ),
                prop::sample::select(vec![-90, 0, 90, 180]),
                any::<usize>(),
            )
        }

        fn any_assembly() -> impl Strategy<Value = Assembly> {
            prop::collection::vec(any_module(), 1..12).prop_map(|raw| {
                let modules = raw
                    .into_iter()
                    .enumerate()
                    .map(
                        |(i, (code, inverted, serial, port, angle, parent))| AssemblyModule {
                            code,
                            inverted,
                            serial,
                            mount: (i > 0).then(|| Mount {
                                parent: parent % i,
                                port,
                                angle,
                            }),
                        },
                    )
                    .collect();
                preorder(modules)
            })
        }

        /// A random valid chain of the default catalog: every interface fits the next, tools
        /// only at the ends (an inverted one only at the base), every angle and direction.
        fn valid_chain() -> impl Strategy<Value = Assembly> {
            let steps = prop::collection::vec(
                (
                    any::<u32>(),
                    any::<bool>(),
                    prop::sample::select(vec![-90, 0, 90, 180]),
                ),
                1..10,
            );
            (steps, any::<bool>(), any::<u32>()).prop_map(|(steps, end_with_tool, tool_pick)| {
                let catalog = catalog();
                let mut codes: Vec<&String> = catalog.types.keys().collect();
                codes.sort();
                let mut modules: Vec<AssemblyModule> = Vec::new();
                let mut port_size: Option<String> = None;
                for (pick, inverted, angle) in steps {
                    let fits: Vec<(&String, bool)> = codes
                        .iter()
                        .flat_map(|c| [(*c, false), (*c, true)])
                        .filter(|(c, inv)| {
                            let t = &catalog.types[*c];
                            let attach = if *inv {
                                t.outputs.first().map(|o| &o.size)
                            } else {
                                Some(&t.input.size)
                            };
                            let tool = t.kind == ModuleKind::Tool;
                            !tool
                                && *inv == inverted
                                && port_size.as_ref().is_none_or(|p| attach == Some(p))
                        })
                        .collect();
                    let Some((code, inv)) = fits.get(pick as usize % fits.len().max(1)).copied()
                    else {
                        break;
                    };
                    let t = &catalog.types[code];
                    port_size = Some(if inv {
                        t.input.size.clone()
                    } else {
                        t.outputs[0].size.clone()
                    });
                    let index = modules.len();
                    modules.push(AssemblyModule {
                        code: code.clone(),
                        inverted: inv,
                        serial: None,
                        mount: (index > 0).then(|| Mount {
                            parent: index - 1,
                            port: None,
                            angle,
                        }),
                    });
                }
                if modules.is_empty() {
                    modules.push(AssemblyModule {
                        code: "L".into(),
                        inverted: false,
                        serial: None,
                        mount: None,
                    });
                    port_size = Some("large".into());
                }
                if end_with_tool {
                    let tools: Vec<&&String> = codes
                        .iter()
                        .filter(|c| {
                            let t = &catalog.types[**c];
                            t.kind == ModuleKind::Tool && Some(&t.input.size) == port_size.as_ref()
                        })
                        .collect();
                    if let Some(code) = tools.get(tool_pick as usize % tools.len().max(1)) {
                        let index = modules.len();
                        modules.push(AssemblyModule {
                            code: (**code).clone(),
                            inverted: false,
                            serial: None,
                            mount: Some(Mount {
                                parent: index - 1,
                                port: None,
                                angle: 90,
                            }),
                        });
                    }
                }
                Assembly { modules }
            })
        }

        proptest! {
            #[test]
            fn printing_then_parsing_is_the_identity(assembly in any_assembly()) {
                let text = assembly.to_notation();
                let parsed = parse(&text).map_err(|e| TestCaseError::fail(format!("{text}: {e}")))?;
                prop_assert_eq!(&parsed.assembly, &assembly, "{}", text);
                prop_assert_eq!(parsed.assembly.to_notation(), text);
            }

            #[test]
            fn valid_robots_round_trip_through_their_canonical_string(assembly in valid_chain()) {
                let catalog = catalog();
                let robot = Robot::from_assembly(&assembly, &catalog)
                    .map_err(|e| TestCaseError::fail(format!("{}: {e:?}", assembly.to_notation())))?;
                let chain = robot.chain();
                let reparsed = parse(&chain).unwrap().assembly;
                prop_assert_eq!(&reparsed, &robot.assembly());
                let again = Robot::from_assembly(&reparsed, &catalog).unwrap();
                prop_assert_eq!(again.chain(), chain);
            }

            #[test]
            fn poses_after_a_turn_computed_again_in_part_are_the_whole_computations(
                assembly in valid_chain(),
                angles in prop::collection::vec(-3.0f64..3.0, 10),
                turn in -3.0f64..3.0,
            ) {
                let robot = Robot::from_assembly(&assembly, &catalog()).unwrap();
                let plan = crate::model::kinematics::KinematicPlan::new(&robot);
                let before = plan.forward(&angles);
                let n = robot.modules.len();
                // Each joint alone, and each with the next one (a scan's partner).
                let turns = (0..n).map(|j| vec![j]).chain((1..n).map(|j| vec![j - 1, j]));
                for turned in turns {
                    let mut after = angles.clone();
                    for &j in &turned {
                        after[j] += turn;
                    }
                    prop_assert_eq!(
                        plan.forward_turning(&after, &before, &turned),
                        plan.forward(&after),
                        "{} turning {:?}", robot.chain(), turned
                    );
                }
            }
        }
    }
}
