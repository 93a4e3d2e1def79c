// The demos of the gallery, in teaching order. Used by the gallery page, the thumbnail
// script and the tests that visit every page.
export const PAGES = [
  {
    name: 'affine',
    thumbState: { tx: 1.5, alpha: 30, beta: -15, sx: 1.4 },
    title: { en: 'Affine transforms', zh: '仿射变换' },
    line: {
      en: 'Translate, scale and rotate in 3D with one 4×4 matrix, and see why the order of T·R·S matters.',
      zh: '用一个 4×4 齐次矩阵完成三维平移、缩放和旋转，并看清 T·R·S 的顺序为什么重要。',
    },
  },
  {
    name: 'euler',
    thumbState: { alpha: 30, beta: 20, gamma: 10 },
    title: { en: 'Euler angles', zh: '欧拉角' },
    line: {
      en: 'Yaw, pitch and roll the airplane with three sliders; the matrix of all 24 conventions, in numbers and symbols.',
      zh: '用三个滑块让飞机偏航、俯仰、横滚；24 种顺规的旋转矩阵，数值与符号并列。',
    },
  },
  {
    name: 'gimbal-lock',
    thumbState: { alpha: 25, beta: 60, gamma: 20 },
    title: { en: 'Gimbal lock', zh: '万向节死锁' },
    line: {
      en: 'Three nested rings show how pitch ±90° makes two angles turn about one axis, and how quaternions avoid it.',
      zh: '三层嵌套的环展示俯仰 ±90° 时两个角为何绕同一轴转动，以及四元数如何避开它。',
    },
  },
  {
    name: 'phone',
    thumbState: { alpha: 30, beta: 55, gamma: -25 },
    title: { en: 'Your phone’s orientation', zh: '你的手机的姿态' },
    line: {
      en: 'Your phone’s sensor reports its pose as Euler angles (Z-X′-Y″): turn it and watch α, β, γ, the quaternion, and gimbal lock when it stands upright.',
      zh: '手机传感器用欧拉角（Z-X′-Y″）报告姿态：转动手机，看 α、β、γ、四元数，以及竖起时的万向节死锁。',
    },
  },
  {
    name: 'axis-angle',
    thumbState: { x: 1, y: 1, z: 0, alpha: 60 },
    title: { en: 'Axis-angle and quaternions', zh: '轴角与四元数' },
    line: {
      en: 'Pick an axis and an angle; the quaternion (u·sin(α/2), cos(α/2)) turns the airplane about the red line.',
      zh: '选一根轴和一个角度；四元数 (u·sin(α/2), cos(α/2)) 让飞机绕红色轴线转动。',
    },
  },
  {
    name: 'spinning-top',
    thumbState: { time: 0.4 },
    title: { en: 'Spinning top', zh: '陀螺' },
    line: {
      en: 'The lesson’s exercise: a top spins about its own axis while that axis precesses, built from affine transforms.',
      zh: '本课练习：陀螺绕自身轴自转，同时自转轴绕竖直轴进动，全部由仿射变换组成。',
    },
  },
  {
    name: 'interpolation',
    title: { en: 'Interpolating rotations', zh: '旋转插值' },
    line: {
      en: 'Why not just interpolate the angles? Euler-angle lerp, nlerp and slerp side by side, with their paths and speeds.',
      zh: '为什么不直接对角度插值？欧拉角线性插值、nlerp 与 slerp 并排比较，看路径与速度。',
    },
  },
  {
    name: 'conversions',
    title: { en: 'Conversions playground', zh: '旋转表示换算' },
    line: {
      en: 'Edit Euler angles (24 conventions), a quaternion, a matrix or an axis-angle; the others follow. Copy it as code.',
      zh: '编辑欧拉角（24 种顺规）、四元数、矩阵或轴角，其余表示随之更新；还可复制为代码。',
    },
  },
  {
    name: 'look-at',
    thumbState: { tx: -4, ty: 3, tz: -2, method: 'fromUnitVectors' },
    title: { en: 'Pointing the airplane', zh: '让飞机指向目标' },
    line: {
      en: 'Turn the nose to a target you drag: the shortest arc banks the wings, lookRotation keeps them level, and straight behind is a flip.',
      zh: '把机头转向你拖动的目标：最短弧会让机翼倾斜，lookRotation 保持机翼水平，而正后方会出现翻转。',
    },
  },
  {
    name: 'double-cover',
    thumbState: { x: 0, y: 0, z: 1, alpha: 300, relaxed: false },
    title: { en: 'Quaternions turn twice', zh: '四元数要转两圈' },
    line: {
      en: 'At 360° the airplane is back but its quaternion is −q; only 720° brings q back. The 3-sphere and the belt trick show why.',
      zh: '转 360° 时飞机回到原样，四元数却成了 −q；要转 720° 才回到 q。三维球面和皮带戏法说明其中道理。',
    },
  },
  {
    name: 'exp-map',
    thumbState: { vx: 0.8, vy: 0.6, vz: 0, wx: 0, wy: 1, wz: 0.5, time: 4 },
    title: { en: 'Rotation vectors', zh: '旋转向量' },
    line: {
      en: 'Every rotation is a point of the ball of radius π; integrate a constant angular velocity and watch the path jump across its surface.',
      zh: '每个旋转都是半径为 π 的球中的一个点；对恒定角速度积分，看路径在球面上跳到对面。',
    },
  },
  {
    name: 'swing-twist',
    thumbState: { alpha: 50, beta: 35, gamma: 60, twistAxis: 'z', limit: false },
    title: { en: 'Swing and twist', zh: '摆动与扭转' },
    line: {
      en: 'Split any rotation into a twist about the airplane’s own axis and a swing that tilts it; clamp the twist like a joint.',
      zh: '把任意旋转拆成绕飞机自身轴的扭转和倾斜该轴的摆动；像关节一样限制扭转。',
    },
  },
  {
    name: 'challenges',
    thumbState: { level: '2', target: 1, alpha: 20, beta: 10, gamma: 0 },
    title: { en: 'Challenges', zh: '挑战' },
    line: {
      en: 'Match a ghost airplane: one slider, then three Euler angles, then axis-angle, then a typed quaternion; a hint says which control brings you closer.',
      zh: '对准一架虚影飞机：先一个滑块，再三个欧拉角，然后轴角，最后输入四元数；提示告诉你调哪个控件会更近。',
    },
  },
  {
    name: 'exercises',
    // The picture alone says little here: the thumbnail is the top of the panel, with the
    // list, the statement and the formula (thumbSelector, see scripts/thumbnails.js).
    thumbState: { exercise: 'axis-angle' },
    thumbSelector: '.panel',
    title: { en: 'Write the code', zh: '动手写代码' },
    line: {
      en: 'Write the lesson’s functions yourself, from rotation matrices to the spinning top and slerp; the page runs them, draws them and tells you which mistake you made.',
      zh: '亲手写出本课的函数，从旋转矩阵到陀螺和 slerp；页面会运行并画出结果，还会指出你犯了哪种错误。',
    },
  },
];
