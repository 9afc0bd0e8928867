kanegen_derive::model! {
    name spinning;
    title "Free body with quaternion attitude";
    inertial N, origin O;
    parameter m "kg", Ixx "kg m^2", Iyy "kg m^2", Izz "kg m^2";
    coordinates e0, e1, e2, e3;
    speeds p "rad/s", q "rad/s", r "rad/s";
    frame B = quaternion(N, e0, e1, e2, e3) with angular velocity [p, q, 0];
    body b { mass: m, centre: O, frame: B, inertia: diag(Ixx, Iyy, Izz) }
}

fn main() {}
