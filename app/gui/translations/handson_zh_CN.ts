<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>DesktopHand</name>
    <message>
        <location filename="../Dialogs.cpp" line="121"/>
        <source>move left</source>
        <translation>向左移动</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="122"/>
        <source>move right</source>
        <translation>向右移动</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="123"/>
        <source>move up</source>
        <translation>向上移动</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="124"/>
        <source>move down</source>
        <translation>向下移动</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="125"/>
        <source>move away from you</source>
        <translation>向远处移动</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="126"/>
        <source>move toward you</source>
        <translation>向近处移动</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="127"/>
        <source>turn left</source>
        <translation>向左转</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="128"/>
        <source>turn right</source>
        <translation>向右转</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="129"/>
        <source>tilt the fingers up</source>
        <translation>手指向上倾斜</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="130"/>
        <source>tilt the fingers down</source>
        <translation>手指向下倾斜</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="131"/>
        <source>roll the wrist left</source>
        <translation>手腕向左滚转</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="132"/>
        <source>roll the wrist right</source>
        <translation>手腕向右滚转</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="133"/>
        <source>close the hand (release: open)</source>
        <translation>握拳（松开：张开）</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="134"/>
        <source>pinch thumb and index</source>
        <translation>拇指与食指捏合</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="135"/>
        <source>keep the hand closed / open it again</source>
        <translation>保持握拳 / 再次张开</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="136"/>
        <source>switch between right and left hand</source>
        <translation>切换左右手</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="137"/>
        <source>back to the start pose</source>
        <translation>回到起始姿态</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../Dialogs.cpp" line="143"/>
        <source>The desktop hand</source>
        <translation>桌面手</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="144"/>
        <source>Without a tracker, the mouse and keyboard drive the virtual hand. Click into the view first. Hold Alt (or use the middle button) to turn the camera with the mouse instead.</source>
        <translation>没有跟踪器时，由鼠标和键盘驱动虚拟手。请先点击视图。按住 Alt（或使用中键）可改用鼠标旋转相机。</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="154"/>
        <source>Overlays</source>
        <translation>叠加显示</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="155"/>
        <source>Particles</source>
        <translation>粒子</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="156"/>
        <source>the physical particles on the skin that touch, push and rub parts</source>
        <translation>皮肤上接触、推动和摩擦零件的物理粒子</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="158"/>
        <source>Bones</source>
        <translation>骨骼</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="159"/>
        <source>the rigid capsule skeleton the tracker drives</source>
        <translation>由跟踪器驱动的刚性胶囊骨架</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="160"/>
        <source>Contacts</source>
        <translation>接触</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="161"/>
        <source>where skin or bone touches a part, with the surface normal</source>
        <translation>皮肤或骨骼接触零件的位置，以及表面法线</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="163"/>
        <source>Grasp state</source>
        <translation>抓取状态</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="164"/>
        <source>parts coloured grey (free), yellow (touched), green (grasped), blue (bound: held rigidly), orange (just released)</source>
        <translation>零件颜色：灰色（自由）、黄色（接触）、绿色（抓取）、蓝色（绑定：刚性握持）、橙色（刚释放）</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="168"/>
        <source>Opposing pair</source>
        <translation>对向接触对</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="169"/>
        <source>the two contacts whose normals oppose and so hold the part (magenta line), with their normals (yellow): why a part is held</source>
        <translation>法线相对、从而握住零件的两个接触点（品红色连线）及其法线（黄色）：零件为何被握住</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="180"/>
        <source>HandsOn help</source>
        <translation>HandsOn 帮助</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="191"/>
        <source>About HandsOn</source>
        <translation>关于 HandsOn</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="192"/>
        <source>&lt;h3&gt;HandsOn %1&lt;/h3&gt;&lt;p&gt;Assembly training with a physics-based virtual hand: a rigid capsule skeleton, a skinned mesh and physical particles on the skin, with an assisted grasp.&lt;/p&gt;&lt;p&gt;Qt %2 · VTK %3 · Eigen %4.%5.%6&lt;/p&gt;</source>
        <translation>&lt;h3&gt;HandsOn %1&lt;/h3&gt;&lt;p&gt;基于物理的虚拟手装配培训：刚性胶囊骨架、蒙皮网格和皮肤上的物理粒子，并带有辅助抓取。&lt;/p&gt;&lt;p&gt;Qt %2 · VTK %3 · Eigen %4.%5.%6&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="205"/>
        <location filename="../Dialogs.cpp" line="214"/>
        <source>Import a part</source>
        <translation>导入零件</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="206"/>
        <source>CAD parts, meshes and scans (*.step *.stp *.iges *.igs *.stl *.obj *.ply *.pcd);;All files (*)</source>
        <translation>CAD 零件、网格和扫描 (*.step *.stp *.iges *.igs *.stl *.obj *.ply *.pcd);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="211"/>
        <source>millimetres</source>
        <translation>毫米</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="211"/>
        <source>metres</source>
        <translation>米</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="212"/>
        <source>inches</source>
        <translation>英寸</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="214"/>
        <source>The file&apos;s unit:</source>
        <translation>文件单位：</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="223"/>
        <source>Learning record store (xAPI)</source>
        <translation>学习记录存储 (xAPI)</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="231"/>
        <source>the system&apos;s certificate authorities</source>
        <translation>系统的证书颁发机构</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="233"/>
        <source>an account on this workstation</source>
        <translation>本工作站上的账户</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="234"/>
        <source>the trainee&apos;s e-mail address (their name)</source>
        <translation>学员的电子邮件地址（即其姓名）</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="236"/>
        <source>send pseudonyms, not names</source>
        <translation>发送化名而非姓名</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="238"/>
        <source>xAPI endpoint (empty: none)</source>
        <translation>xAPI 端点（留空：不发送）</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="239"/>
        <source>Key</source>
        <translation>密钥</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="240"/>
        <source>Secret (kept in the system keyring)</source>
        <translation>密钥（保存在系统钥匙环中）</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="241"/>
        <source>Certificate authority file (HTTPS)</source>
        <translation>证书颁发机构文件（HTTPS）</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="242"/>
        <source>The trainee as</source>
        <translation>学员身份</translation>
    </message>
</context>
<context>
    <name>handson::gui::LearningRecords</name>
    <message>
        <location filename="../LearningRecords.cpp" line="28"/>
        <location filename="../LearningRecords.cpp" line="126"/>
        <source>Learning records (xAPI): no LRS (File ▸ Learning record store)</source>
        <translation>学习记录 (xAPI)：未设置 LRS（文件 ▸ 学习记录存储）</translation>
    </message>
    <message>
        <location filename="../LearningRecords.cpp" line="71"/>
        <source>Learning records (xAPI): sending what waits to %1…</source>
        <translation>学习记录（xAPI）：正在把等待中的语句发送到 %1…</translation>
    </message>
    <message>
        <location filename="../LearningRecords.cpp" line="98"/>
        <source>Learning records (xAPI): sending trial %1 to %2…</source>
        <translation>学习记录（xAPI）：正在把第 %1 次试验发送到 %2…</translation>
    </message>
    <message>
        <location filename="../LearningRecords.cpp" line="128"/>
        <source>Learning records (xAPI): off: %1</source>
        <translation>学习记录 (xAPI)：已关闭：%1</translation>
    </message>
    <message>
        <location filename="../LearningRecords.cpp" line="132"/>
        <source>Learning records (xAPI): all sent to %1 (%2 trials)</source>
        <translation>学习记录 (xAPI)：已全部发送到 %1（%2 次试验）</translation>
    </message>
    <message>
        <location filename="../LearningRecords.cpp" line="135"/>
        <source>Learning records (xAPI): %1 statements waiting for %2</source>
        <translation>学习记录 (xAPI)：%1 条语句等待发送到 %2</translation>
    </message>
    <message>
        <location filename="../LearningRecords.cpp" line="138"/>
        <source>(%1 refused by the LRS)</source>
        <translation>（LRS 拒绝了 %1 条）</translation>
    </message>
</context>
<context>
    <name>handson::gui::LivePanel</name>
    <message>
        <location filename="../LivePanel.cpp" line="55"/>
        <source>Desktop hand: mouse or WASD/arrows move, wheel or PageUp/PageDown depth, Space grips, Shift pinches, Q/E R/F Z/C turn, G locks the grip, H switches hands, Backspace resets; Alt+drag turns the camera. (F1: help)</source>
        <translation>桌面手：鼠标或 WASD/方向键移动，滚轮或 PageUp/PageDown 调整深度，空格握拳，Shift 捏合，Q/E R/F Z/C 转动，G 锁定握持，H 切换左右手，Backspace 复位；Alt+拖动旋转相机。（F1：帮助）</translation>
    </message>
    <message>
        <location filename="../LivePanel.cpp" line="79"/>
        <source>USB: cannot be read (%1)</source>
        <translation>USB：无法读取（%1）</translation>
    </message>
    <message>
        <location filename="../LivePanel.cpp" line="81"/>
        <source>USB: no hand tracker attached (%1 devices)</source>
        <translation>USB：未连接手部跟踪器（%1 个设备）</translation>
    </message>
    <message>
        <location filename="../LivePanel.cpp" line="87"/>
        <source>USB: %1 (suggested input: %2)</source>
        <translation>USB：%1（建议输入：%2）</translation>
    </message>
    <message>
        <location filename="../LivePanel.cpp" line="96"/>
        <source>seeking in the replay…</source>
        <translation>正在回放中定位…</translation>
    </message>
    <message>
        <location filename="../LivePanel.cpp" line="110"/>
        <source>view %1 fps · simulation %2 frames/s · %3 ms a frame · %4 contacts · held: %5</source>
        <translation>视图 %1 fps · 仿真 %2 帧/秒 · 每帧 %3 毫秒 · %4 个接触 · 握持：%5</translation>
    </message>
    <message>
        <location filename="../LivePanel.cpp" line="116"/>
        <source>nothing</source>
        <translation>无</translation>
    </message>
    <message>
        <location filename="../LivePanel.cpp" line="119"/>
        <source> · on the floor: %1 (Trial ▸ Put the parts back)</source>
        <translation> · 掉在地上：%1（试验 ▸ 把零件放回原处）</translation>
    </message>
    <message>
        <location filename="../LivePanel.cpp" line="122"/>
        <source>%1: %2, %3 Hz, confidence %4</source>
        <translation>%1：%2，%3 Hz，置信度 %4</translation>
    </message>
    <message>
        <location filename="../LivePanel.cpp" line="130"/>
        <source>%1: %2 s of %3 s</source>
        <translation>%1：%2 秒 / %3 秒</translation>
    </message>
</context>
<context>
    <name>handson::gui::MainMenus</name>
    <message>
        <location filename="../MainMenus.cpp" line="74"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="75"/>
        <source>&amp;Open scene file…</source>
        <translation>打开场景文件(&amp;O)…</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="76"/>
        <source>&amp;Import a part (STEP, IGES, STL, OBJ, PLY, PCD)…</source>
        <translation>导入零件(&amp;I)（STEP、IGES、STL、OBJ、PLY、PCD）…</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="77"/>
        <source>Open a recorded &amp;grasp (hand and object)…</source>
        <translation>打开录制的抓取(&amp;G)（手和物体）…</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="78"/>
        <source>&amp;Records database…</source>
        <translation>记录数据库(&amp;R)…</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="79"/>
        <source>&amp;Learning record store (xAPI)…</source>
        <translation>学习记录存储 (xAPI)(&amp;L)…</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="80"/>
        <source>&amp;Export records…</source>
        <translation>导出记录(&amp;E)…</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="81"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="82"/>
        <source>&amp;Scene</source>
        <translation>场景(&amp;S)</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="83"/>
        <source>&amp;Trial</source>
        <translation>试验(&amp;T)</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="84"/>
        <source>&amp;Start</source>
        <translation>开始(&amp;S)</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="85"/>
        <source>S&amp;top</source>
        <translation>停止(&amp;T)</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="86"/>
        <source>&amp;Put the parts back</source>
        <translation>把零件放回原处(&amp;P)</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="87"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="88"/>
        <source>Trainee&apos;s view</source>
        <translation>学员视角</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="89"/>
        <source>Overview</source>
        <translation>总览</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="90"/>
        <source>Close-up on the current step</source>
        <translation>当前步骤特写</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="91"/>
        <source>Overlays</source>
        <translation>叠加显示</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="92"/>
        <source>Skin particles</source>
        <translation>皮肤粒子</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="92"/>
        <source>Bone capsules</source>
        <translation>骨骼胶囊</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="93"/>
        <source>Contacts and normals</source>
        <translation>接触点与法线</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="93"/>
        <source>Grasp state of each part</source>
        <translation>各零件的抓取状态</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="94"/>
        <source>Opposing contact pair</source>
        <translation>对向接触对</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="97"/>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="98"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="99"/>
        <source>Desktop hand and overlays</source>
        <translation>桌面手与叠加显示</translation>
    </message>
    <message>
        <location filename="../MainMenus.cpp" line="100"/>
        <source>&amp;About HandsOn</source>
        <translation>关于 HandsOn(&amp;A)</translation>
    </message>
</context>
<context>
    <name>handson::gui::MainWindow</name>
    <message>
        <location filename="../MainWindow.cpp" line="183"/>
        <source>HandsOn — assembly training</source>
        <translation>HandsOn — 装配培训</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="184"/>
        <source>Trial</source>
        <translation>试验</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="185"/>
        <source>Task</source>
        <translation>任务</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="186"/>
        <source>Live</source>
        <translation>实时</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="187"/>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="379"/>
        <source>Hand-object recordings (*.json)</source>
        <translation>手与物体的录制（*.json）</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="277"/>
        <location filename="../MainWindow.cpp" line="366"/>
        <source>A trial is running</source>
        <translation>试验进行中</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="278"/>
        <source>Quit and drop the trial that is running? It will not be saved.</source>
        <translation>退出并放弃正在进行的试验？它不会被保存。</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="341"/>
        <source>A scene is still loading.</source>
        <translation>场景仍在加载。</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="347"/>
        <source>Loading %1…</source>
        <translation>正在加载 %1…</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="367"/>
        <source>End the trial that is running (it will not be saved) and put the parts back?</source>
        <translation>结束正在进行的试验（不会保存）并把零件放回原处？</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="374"/>
        <source>The parts are back where the scene has them.</source>
        <translation>零件已放回场景中的原位。</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="378"/>
        <source>Open a recorded grasp</source>
        <translation>打开录制的抓取</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="404"/>
        <source>The scene cannot be loaded: %1</source>
        <translation>无法加载场景：%1</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="411"/>
        <source>The scene cannot be shown: %1</source>
        <translation>无法显示场景：%1</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="433"/>
        <source>%1 loaded</source>
        <translation>%1 已加载</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="441"/>
        <source>Open a scene file</source>
        <translation>打开场景文件</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="442"/>
        <source>HandsOn scenes (*.json)</source>
        <translation>HandsOn 场景 (*.json)</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="481"/>
        <source>Play a recording</source>
        <translation>播放录制文件</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="482"/>
        <source>Hand recordings (*.jsonl *.json.lz *.lz);;All files (*)</source>
        <translation>手部录制 (*.jsonl *.json.lz *.lz);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="492"/>
        <source>This input cannot be used: %1</source>
        <translation>无法使用此输入：%1</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="506"/>
        <source>Type or choose the trainee&apos;s name first.</source>
        <translation>请先输入或选择学员姓名。</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="531"/>
        <source>The trial was stopped; it is not saved.</source>
        <translation>试验已停止，未保存。</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="541"/>
        <source>(Not saved: the records are not available.)</source>
        <translation>（未保存：记录不可用。）</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="549"/>
        <source>The trial could not be saved: %1</source>
        <translation>无法保存试验：%1</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="565"/>
        <source>Choose a trial in the list to replay it.</source>
        <translation>请在列表中选择要回放的试验。</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="575"/>
        <source>Replaying trial %1 of %2 (%3).</source>
        <translation>正在回放第 %1 次试验：%2（%3）。</translation>
    </message>
    <message>
        <location filename="../MainWindow.cpp" line="580"/>
        <source>This trial cannot be replayed: %1</source>
        <translation>无法回放此试验：%1</translation>
    </message>
</context>
<context>
    <name>handson::gui::QuestionnaireDialog</name>
    <message>
        <location filename="../Dialogs.cpp" line="32"/>
        <source>How was this trial?</source>
        <translation>这次试验感觉如何？</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="34"/>
        <source>Please rate this trial from 0 (not at all) to 10 (fully).</source>
        <translation>请为本次试验打分，0（完全不）到 10（完全）。</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="36"/>
        <source>Comprehensibility: the task was easy to understand</source>
        <translation>可理解性：任务容易理解</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="37"/>
        <source>Complexity: the operation was simple to do</source>
        <translation>复杂度：操作简单易做</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="38"/>
        <source>Stability: held parts stayed in the hand</source>
        <translation>稳定性：握住的零件留在手中</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="39"/>
        <source>Similarity to real operation</source>
        <translation>与真实操作的相似度</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="58"/>
        <source>Anything else? (optional)</source>
        <translation>还有其他意见吗？（可选）</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="62"/>
        <source>Submit</source>
        <translation>提交</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="63"/>
        <source>Skip</source>
        <translation>跳过</translation>
    </message>
</context>
<context>
    <name>handson::gui::RecordsDesk</name>
    <message>
        <location filename="../RecordsDesk.cpp" line="84"/>
        <source>The records server %1 cannot be reached: trials are kept on this workstation and sent when it is back.</source>
        <translation>无法连接记录服务器 %1：试验保存在本工作站，服务器恢复后发送。</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="92"/>
        <source>The records cannot be opened, so trials will not be saved: %1</source>
        <translation>无法打开记录，试验将不会被保存：%1</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="104"/>
        <source>Records database</source>
        <translation>记录数据库</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="105"/>
        <source>sqlite:PATH, or postgresql://USER:PASSWORD@HOST:PORT/DATABASE (empty: this workstation&apos;s file; the password is kept in the system keyring)</source>
        <translation>sqlite:路径，或 postgresql://用户:密码@主机:端口/数据库（留空：本工作站的文件；密码保存在系统钥匙环中）</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="172"/>
        <source>next: trial %1 of this task with this method</source>
        <translation>下一次：此任务此方法的第 %1 次试验</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="191"/>
        <source>Trainer account %1 created: the first of these records.</source>
        <translation>已创建培训师账户 %1：这些记录的第一个账户。</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="205"/>
        <location filename="../RecordsDesk.cpp" line="222"/>
        <source>Only a signed-in trainer may export.</source>
        <translation>只有已登录的培训师可以导出。</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="208"/>
        <source>Export the records into</source>
        <translation>将记录导出到</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="211"/>
        <source>Pseudonymise?</source>
        <translation>匿名化？</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="212"/>
        <source>Replace trainee names by pseudonyms (for sharing outside the company)?</source>
        <translation>用化名替换学员姓名（用于在公司外部共享）？</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="226"/>
        <source>An export is still being written.</source>
        <translation>上一次导出仍在写入。</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="240"/>
        <source>Exported %1 trials into %2.</source>
        <translation>已将 %1 次试验导出到 %2。</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="243"/>
        <source>The export failed: %1</source>
        <translation>导出失败：%1</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="248"/>
        <source>Exporting the records into %1…</source>
        <translation>正在把记录导出到 %1…</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="269"/>
        <source>Saving trial %1 to the records…</source>
        <translation>正在把第 %1 次试验保存到记录…</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="297"/>
        <source>Saved on this workstation; it is sent when the records server is back.</source>
        <translation>已保存在本工作站；记录服务器恢复后发送。</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="321"/>
        <source>The answers cannot be saved while the trial waits to be sent.</source>
        <translation>试验等待发送期间无法保存答卷。</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="326"/>
        <source>Saving the answers to the records…</source>
        <translation>正在将答案保存到记录…</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="339"/>
        <source>Thank you: the answers are saved.</source>
        <translation>谢谢：答卷已保存。</translation>
    </message>
    <message>
        <location filename="../RecordsDesk.cpp" line="341"/>
        <source>The answers could not be saved: %1</source>
        <translation>无法保存答卷：%1</translation>
    </message>
</context>
<context>
    <name>handson::gui::ReplayPanel</name>
    <message>
        <location filename="../ReplayPanel.cpp" line="37"/>
        <source>Replay</source>
        <translation>回放</translation>
    </message>
    <message>
        <location filename="../ReplayPanel.cpp" line="38"/>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
</context>
<context>
    <name>handson::gui::ResultsPanel</name>
    <message>
        <location filename="../ResultsPanel.cpp" line="82"/>
        <source>Trainer sign-in…</source>
        <translation>培训师登录…</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="83"/>
        <source>Signed in: %1</source>
        <translation>已登录：%1</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="84"/>
        <source>Export…</source>
        <translation>导出…</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="85"/>
        <source>Trials</source>
        <translation>试验</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="86"/>
        <source>Summary</source>
        <translation>汇总</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="87"/>
        <source>Trainee</source>
        <translation>学员</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="87"/>
        <location filename="../ResultsPanel.cpp" line="89"/>
        <source>Task</source>
        <translation>任务</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="87"/>
        <location filename="../ResultsPanel.cpp" line="89"/>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="87"/>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="88"/>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="88"/>
        <location filename="../ResultsPanel.cpp" line="90"/>
        <source>Time (s)</source>
        <translation>时间（秒）</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="88"/>
        <source>Started</source>
        <translation>开始时间</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="89"/>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="89"/>
        <source>Success (%)</source>
        <translation>成功率（%）</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="90"/>
        <source>Frame rate (Hz)</source>
        <translation>帧率（Hz）</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="91"/>
        <source>Drops / trial</source>
        <translation>每次掉落</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="126"/>
        <source>The results cannot be read: %1</source>
        <translation>无法读取结果：%1</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="133"/>
        <source>success</source>
        <translation>成功</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="133"/>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location filename="../ResultsPanel.cpp" line="150"/>
        <source>Sign in as a trainer to see everyone&apos;s summary and charts.</source>
        <translation>以培训师身份登录以查看所有人的汇总和图表。</translation>
    </message>
</context>
<context>
    <name>handson::gui::TaskPanel</name>
    <message>
        <location filename="../TaskPanel.cpp" line="61"/>
        <source>All steps done.</source>
        <translation>所有步骤已完成。</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="72"/>
        <source>  (%1 s)</source>
        <translation>  （%1 秒）</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="82"/>
        <source>%1 s of %2 s</source>
        <translation>%1 秒 / %2 秒</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="84"/>
        <source>replay %1 s of %2 s</source>
        <translation>回放 %1 秒 / %2 秒</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="88"/>
        <source>time limit %1 s</source>
        <translation>时间限制 %1 秒</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="117"/>
        <source>free</source>
        <translation>未拧入</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="120"/>
        <source>running in</source>
        <translation>正在拧入</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="123"/>
        <source>seated</source>
        <translation>已贴合</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="126"/>
        <source>cross-threaded: jammed</source>
        <translation>错牙：卡住</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="130"/>
        <source>&lt;b&gt;%1&lt;/b&gt;: %2, %3 N·m (achieved %4 N·m), %5 turns</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;：%2，%3 N·m（达到 %4 N·m），%5 圈</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="136"/>
        <source>; %1 on</source>
        <translation>；%1 已套上</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="141"/>
        <source>CLICK at %1 N·m (%2 clicks)</source>
        <translation>咔嗒 %1 N·m（%2 次）</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="159"/>
        <source>Success: all %1 steps in %2 s.</source>
        <translation>成功：%1 个步骤全部完成，用时 %2 秒。</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="163"/>
        <source>Failed: the time limit ran out with %1 of %2 steps done.</source>
        <translation>失败：时间已到，完成了 %1/%2 个步骤。</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="167"/>
        <source>Not finished: the input ended with %1 of %2 steps done.</source>
        <translation>未完成：输入结束时完成了 %1/%2 个步骤。</translation>
    </message>
    <message>
        <location filename="../TaskPanel.cpp" line="171"/>
        <source>Drops: %1.</source>
        <translation>掉落：%1 次。</translation>
    </message>
</context>
<context>
    <name>handson::gui::TrainerDialog</name>
    <message>
        <location filename="../Dialogs.cpp" line="89"/>
        <source>Trainer sign-in</source>
        <translation>培训师登录</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="96"/>
        <source>Trainer</source>
        <translation>培训师</translation>
    </message>
    <message>
        <location filename="../Dialogs.cpp" line="97"/>
        <source>Password</source>
        <translation>密码</translation>
    </message>
</context>
<context>
    <name>handson::gui::TrialController</name>
    <message>
        <location filename="../TrialController.cpp" line="127"/>
        <source>The hand script cannot be used here (%1): the desktop hand is the input.</source>
        <translation>此处无法使用手部脚本（%1）：改用桌面手作为输入。</translation>
    </message>
    <message>
        <location filename="../TrialController.cpp" line="355"/>
        <source>Replay ended at %1 s.</source>
        <translation>回放在 %1 秒结束。</translation>
    </message>
    <message>
        <location filename="../TrialController.cpp" line="386"/>
        <source>%1: %2 %3</source>
        <translation>%1：%2 %3</translation>
    </message>
</context>
<context>
    <name>handson::gui::TrialPanel</name>
    <message>
        <location filename="../TrialPanel.cpp" line="99"/>
        <source>Scene</source>
        <translation>场景</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="99"/>
        <source>Task</source>
        <translation>任务</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="99"/>
        <source>Trainee</source>
        <translation>学员</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="100"/>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="100"/>
        <source>Input</source>
        <translation>输入</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="100"/>
        <source>Trainee seed</source>
        <translation>学员种子</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="100"/>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="106"/>
        <source>the trainee&apos;s name</source>
        <translation>学员姓名</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="107"/>
        <source>Ours: particles and assisted grasp</source>
        <translation>本方法：粒子与辅助抓取</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="107"/>
        <source>Physics only</source>
        <translation>仅物理</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="108"/>
        <source>Gesture binding</source>
        <translation>手势绑定</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="108"/>
        <source>Controller grab</source>
        <translation>手柄抓取</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="111"/>
        <source>Desktop hand (mouse and keys)</source>
        <translation>桌面手（鼠标和键盘）</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="111"/>
        <source>Hand script (reference)</source>
        <translation>手部脚本（参考）</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="112"/>
        <source>Recording…</source>
        <translation>录制文件…</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="112"/>
        <source>Leap Motion</source>
        <translation>Leap Motion</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="112"/>
        <source>OpenXR (Vive)</source>
        <translation>OpenXR（Vive）</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="115"/>
        <source>real time</source>
        <translation>实时</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="115"/>
        <source>2×</source>
        <translation>2×</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="115"/>
        <source>4×</source>
        <translation>4×</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="115"/>
        <source>8×</source>
        <translation>8×</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="116"/>
        <source>as fast as possible</source>
        <translation>尽可能快</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="119"/>
        <source>A synthetic trainee: the script varied by this seed (— : none)</source>
        <translation>合成学员：按此种子变化的脚本（—：无）</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="120"/>
        <source>Start trial</source>
        <translation>开始试验</translation>
    </message>
    <message>
        <location filename="../TrialPanel.cpp" line="121"/>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
</context>
</TS>
