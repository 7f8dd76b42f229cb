// The world of examples/mineflayer, shared by the server (server.js) and
// the bots (run.js): three copies of examples/arena's Task 1 cavern side by
// side on a superflat map, and the mapping between Minecraft's frame and
// libcoil's helpers' frame.
//
// Frames (docs/BINDINGS.md "Mineflayer"; checked by run.js against
// prismarine-physics' own walking direction when it starts):
//   Minecraft is Y-up, the ground plane is x (east) and z (SOUTH).  A
//   mineflayer yaw (bot.entity.yaw, entity.yaw, bot.look) is in radians, 0
//   facing north (-z), growing anticlockwise seen from above: the facing
//   direction is (x, z) = (-sin yaw, -cos yaw).  (mineflayer's api.md says
//   "starting from due east"; its physics disagrees.)
//   libcoil's helpers take a plane with x right, y up, headings
//   anticlockwise from +x.  Seen from above with east right and north up:
//     helper x = x,  helper y = -z,  heading = yaw + pi/2,  yaw = heading - pi/2;
//   a clockwise turn seen from above (yaw decreasing) is rotation label 1.
'use strict';

const W = 20; // interior, metres (blocks): x
const H = 14; // interior: z
const ARENAS = 3;
const FLOOR_Y = 4; // superflat: bedrock 0, dirt 1-3, grass 4; players stand at y = 5
const STAND_Y = FLOOR_Y + 1;
const WALL_HEIGHT = 2;

// Targets (gold blocks set into the floor), at examples/arena's vial
// places: the block whose centre is (u, v) metres from the arena's corner.
const TARGETS = [[2.5, 2.5], [17.5, 2.5], [2.5, 11.5], [17.5, 11.5]];
const PICKUP = 0.8; // reached when the player's feet are this close (horizontally) to a target's centre
const RESPAWN = 10; // seconds until a reached target is back
const START = { u: 10, v: 7, heading: 0.3 }; // helper heading, radians

// Arena a (0, 1, 2): interior x in [x0, x0 + W], z in [z0, z0 + H].
const origin = (a) => ({ x0: 32 * a + 2, z0: 2 });

// Where the imitator stands while it watches (outside arena 0, south of its wall, looking north).
const GALLERY = { x: origin(0).x0 + W / 2, z: origin(0).z0 + H + 3 };

const headingOf = (yaw) => yaw + Math.PI / 2;
const yawOf = (heading) => heading - Math.PI / 2;
// A Minecraft (x, z) in the helpers' plane.
const helperX = (x) => x;
const helperY = (z) => -z;

// The floor blocks of arena a that hold targets: [{x, z, cx, cz}] (block
// coordinates and the block's centre).
function targetBlocks(a) {
  const { x0, z0 } = origin(a);
  return TARGETS.map(([u, v]) => ({ x: x0 + Math.floor(u), z: z0 + Math.floor(v), cx: x0 + u, cz: z0 + v }));
}

module.exports = {
  W, H, ARENAS, FLOOR_Y, STAND_Y, WALL_HEIGHT, TARGETS, PICKUP, RESPAWN, START, GALLERY,
  origin, headingOf, yawOf, helperX, helperY, targetBlocks,
};
