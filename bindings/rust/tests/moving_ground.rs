//! The reference ground's moving shapes (`Ground::set_velocity`,
//! `Ground::move_shape`), held to geometry: vertical rays onto an
//! axis-aligned box top and a plane.
use mfp::{Error, Fixed, Ground, Hit, Quat, Ray, Vec3};

fn center() -> Vec3 {
    Vec3::from_f64(0.0, 0.2, 0.0)
}
fn half() -> Vec3 {
    Vec3::from_f64(0.5, 0.1, 0.5)
}

/// Shape 0 the plane y = 0, shape 1 a box whose top is at center.y + half.y.
fn plane_and_box() -> Ground {
    let mut g = Ground::new().unwrap();
    g.add_plane(Vec3::ZERO, Vec3::Y, 0).unwrap();
    g.add_box(center(), half(), Quat::IDENTITY, 0).unwrap();
    g
}

fn cast_down(g: &Ground, x: f64) -> Hit {
    let ray = Ray {
        origin: Vec3::from_f64(x, 1.0, 0.0),
        direction: -Vec3::Y,
        max_distance: Fixed::from_int(2),
        layer_mask: u32::MAX,
        ..Ray::default()
    };
    let mut hit = [Hit::MISS];
    g.raycast(&[ray], &mut hit);
    assert!(hit[0].is_hit(), "a hit at x {x}");
    hit[0]
}

#[test]
fn a_hit_reports_its_shapes_velocity() {
    let mut g = plane_and_box();
    let v = Vec3::from_f64(1.0, 0.0, -0.5);
    g.set_velocity(1, v).unwrap();
    assert_eq!(cast_down(&g, 0.0).surface_velocity, v, "on the box");
    assert_eq!(cast_down(&g, 2.0).surface_velocity, Vec3::ZERO, "on the plane, off the box");
    g.set_velocity(1, Vec3::ZERO).unwrap();
    assert_eq!(cast_down(&g, 0.0).surface_velocity, Vec3::ZERO, "set back to zero");
}

#[test]
fn a_moved_shapes_hit_moves_by_the_delta() {
    let mut g = plane_and_box();
    let top = center().y.raw() + half().y.raw();
    let before = cast_down(&g, 0.0);
    assert_eq!(before.distance.raw(), Fixed::ONE.raw() - top, "distance to the box top");
    assert_eq!(before.point.y.raw(), top, "the box top");
    let up = Fixed::from_f64(0.25);
    g.move_shape(1, Vec3::new(Fixed::ZERO, up, Fixed::ZERO)).unwrap();
    let after = cast_down(&g, 0.0);
    assert_eq!(after.distance.raw(), Fixed::ONE.raw() - top - up.raw(), "distance after the move");
    assert_eq!(after.point.y.raw(), top + up.raw(), "the moved top");
    assert_eq!(cast_down(&g, 2.0).point.y, Fixed::ZERO, "the plane did not move");
}

#[test]
fn bad_shape_calls_are_refused() {
    let mut g = plane_and_box();
    let before = cast_down(&g, 0.0);
    let far = Vec3::new(Fixed::from_int(mfp::sys::MFP_MAX_COORDINATE), Fixed::ZERO, Fixed::ZERO);
    let fast = Vec3::new(Fixed::from_raw(mfp::sys::MFP_MAX_LENGTH << 16 | 1), Fixed::ZERO, Fixed::ZERO);
    assert_eq!(g.set_velocity(2, Vec3::from_f64(1.0, 0.0, 0.0)), Err(Error::InvalidArg), "shape 2");
    assert_eq!(g.set_velocity(usize::MAX, Vec3::from_f64(1.0, 0.0, 0.0)), Err(Error::InvalidArg), "a shape past i32");
    assert_eq!(g.move_shape(2, Vec3::Y), Err(Error::InvalidArg), "move shape 2");
    assert_eq!(g.set_velocity(1, fast), Err(Error::Range), "a velocity past MFP_MAX_LENGTH");
    assert_eq!(g.move_shape(1, far), Err(Error::Range), "a move past MFP_MAX_COORDINATE");
    assert_eq!(cast_down(&g, 0.0), before, "neither moved nor given a velocity");
}
