<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="lt_LT">
<context>
    <name>DesktopOutput</name>
    <message>
        <source>The keyboard layout &quot;%1&quot;%2 is not known (xkeyboard-config).</source>
        <translation>Klaviatūros išdėstymas „%1“%2 nežinomas (xkeyboard-config).</translation>
    </message>
    <message>
        <source>%1 does not exist: load the uinput kernel module (as root: modprobe uinput; the Quadrobot package loads it at boot).</source>
        <translation>%1 nėra: įkelkite branduolio modulį uinput (administratoriaus teisėmis: modprobe uinput; Quadrobot paketas jį įkelia paleidžiant sistemą).</translation>
    </message>
    <message>
        <source>Permission denied on %1: install the Quadrobot udev rule (60-quadrobot-uinput.rules, in the package) and log in again, so that the user at the seat may create virtual keyboards.</source>
        <translation>Prieiga prie %1 draudžiama: įdiekite Quadrobot udev taisyklę (60-quadrobot-uinput.rules, yra pakete) ir prisijunkite iš naujo, kad prie kompiuterio sėdintis naudotojas galėtų kurti virtualias klaviatūras.</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>Negalima atverti %1: %2</translation>
    </message>
    <message>
        <source>The kernel refused to create Quadrobot&apos;s virtual keyboard and pointer: %1</source>
        <translation>Branduolys atsisakė sukurti Quadrobot virtualią klaviatūrą ir žymeklį: %1</translation>
    </message>
    <message>
        <source>Writing to the virtual device failed: %1</source>
        <translation>Nepavyko rašyti į virtualų įrenginį: %1</translation>
    </message>
    <message>
        <source>The keyboard layout &quot;%1&quot; has no key for &quot;%2&quot;.</source>
        <translation>Klaviatūros išdėstyme „%1“ nėra klavišo simboliui „%2“.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not on the keyboard layout &quot;%2&quot;: set &lt;desktop xkbLayout=&quot;...&quot;&gt; to the session&apos;s layout, or type it another way.</source>
        <translation>„%1“ nėra klaviatūros išdėstyme „%2“: nustatykite &lt;desktop xkbLayout=&quot;...&quot;&gt; pagal seanso išdėstymą arba įveskite kitaip.</translation>
    </message>
    <message>
        <source>Typing into other applications needs an X11 session, but DISPLAY is not set. On Wayland or the console, set &lt;desktop backend=&quot;uinput&quot;&gt;.</source>
        <translation>Norint rašyti į kitas programas, reikia X11 seanso, bet DISPLAY nenustatytas. Wayland aplinkoje ar konsolėje nustatykite &lt;desktop backend=&quot;uinput&quot;&gt;.</translation>
    </message>
    <message>
        <source>Cannot reach the X server %1 to type into other applications (is the desktop running?).</source>
        <translation>Nepavyksta pasiekti X serverio %1, kad būtų galima rašyti į kitas programas (ar darbalaukis veikia?).</translation>
    </message>
    <message>
        <source>The X server %1 has no XTEST extension: Quadrobot cannot type into other applications there.</source>
        <translation>X serveris %1 neturi XTEST plėtinio: Quadrobot ten negali rašyti į kitas programas.</translation>
    </message>
    <message>
        <source>The keyboard layout has no key for &quot;%1&quot; and no free key to borrow for it.</source>
        <translation>Klaviatūros išdėstyme nėra klavišo simboliui „%1“ ir nėra laisvo klavišo, kurį būtų galima jam pasiskolinti.</translation>
    </message>
    <message>
        <source>The X server refused to bind a key for &quot;%1&quot; (X error %2).</source>
        <translation>X serveris atsisakė priskirti klavišą simboliui „%1“ (X klaida %2).</translation>
    </message>
    <message>
        <source>The keyboard layout has no %1 key.</source>
        <translation>Klaviatūros išdėstyme nėra klavišo %1.</translation>
    </message>
    <message>
        <source>U+%1 cannot be typed (a control character).</source>
        <translation>U+%1 negalima įvesti (tai valdymo simbolis).</translation>
    </message>
</context>
<context>
    <name>DeviceSetupScreen</name>
    <message>
        <source>a DeviceSetup screen needs handler=&quot;ID&quot;</source>
        <translation>DeviceSetup ekranui reikia handler=&quot;ID&quot;</translation>
    </message>
</context>
<context>
    <name>FaceGesture</name>
    <message>
        <source>Face camera: %1</source>
        <translation>Veido kamera: %1</translation>
    </message>
    <message>
        <source>Close your eyes</source>
        <translation>Užmerkite akis</translation>
    </message>
    <message>
        <source>Wink your left eye</source>
        <translation>Užmerkite kairę akį</translation>
    </message>
    <message>
        <source>Wink your right eye</source>
        <translation>Užmerkite dešinę akį</translation>
    </message>
    <message>
        <source>Open your mouth wide</source>
        <translation>Plačiai išsižiokite</translation>
    </message>
    <message>
        <source>Raise your eyebrows</source>
        <translation>Pakelkite antakius</translation>
    </message>
    <message>
        <source>Turn your head to your left</source>
        <translation>Pasukite galvą į kairę</translation>
    </message>
    <message>
        <source>Turn your head to your right</source>
        <translation>Pasukite galvą į dešinę</translation>
    </message>
    <message>
        <source>Nod: tip your head down</source>
        <translation>Linktelėkite: palenkite galvą žemyn</translation>
    </message>
    <message>
        <source>I can see your face</source>
        <translation>Matau jūsų veidą</translation>
    </message>
    <message>
        <source>I can&apos;t see your face — please sit in front of the camera</source>
        <translation>Nematau jūsų veido – atsisėskite priešais kamerą</translation>
    </message>
    <message>
        <source>I can see more than one face — only the patient should be close to the camera</source>
        <translation>Matau daugiau nei vieną veidą – prie kameros turi būti tik pacientas</translation>
    </message>
    <message>
        <source>Your head is turned too far — please face the screen</source>
        <translation>Galva pasukta per daug – žiūrėkite į ekraną</translation>
    </message>
    <message>
        <source>It is too dark to see your face — please turn on a light</source>
        <translation>Per tamsu, kad matyčiau jūsų veidą – įjunkite šviesą</translation>
    </message>
</context>
<context>
    <name>FaceSetup</name>
    <message>
        <source>Back</source>
        <translation>Atgal</translation>
    </message>
    <message>
        <source>Face gestures: set-up</source>
        <translation>Veido gestai: sąranka</translation>
    </message>
    <message>
        <source>Last gesture: %1</source>
        <translation>Paskutinis gestas: %1</translation>
    </message>
    <message>
        <source>Step %1 of %2</source>
        <translation>%1 žingsnis iš %2</translation>
    </message>
    <message>
        <source>Stop calibrating</source>
        <translation>Baigti kalibravimą</translation>
    </message>
</context>
<context>
    <name>KeywordTable</name>
    <message>
        <source>%1: &quot;%2&quot; is not one of the keywords (%3); its entry is ignored</source>
        <translation>%1: &quot;%2&quot; nėra vienas iš raktinių žodžių (%3); į šį įrašą neatsižvelgiama</translation>
    </message>
</context>
<context>
    <name>LogViewer</name>
    <message>
        <source>Ready</source>
        <translation>Parengta</translation>
    </message>
</context>
<context>
    <name>Main</name>
    <message>
        <source>F1 or Escape closes this.</source>
        <translation>Uždaroma F1 arba Escape klavišu.</translation>
    </message>
</context>
<context>
    <name>MouseScreen</name>
    <message>
        <source>The pointer cannot be moved: %1</source>
        <translation>Žymeklio negalima perkelti: %1</translation>
    </message>
    <message>
        <source>Choose the cell (zoom %1 of 3)</source>
        <translation>Pasirinkite langelį (priartinimas %1 iš 3)</translation>
    </message>
    <message>
        <source>Moving: select to stop</source>
        <translation>Juda: pasirinkite, kad sustotų</translation>
    </message>
    <message>
        <source>Pointer at %1, %2</source>
        <translation>Žymeklis ties %1, %2</translation>
    </message>
</context>
<context>
    <name>ObjectSelector</name>
    <message>
        <source>No objects found yet — the list fills in as the camera sees them</source>
        <translation>Daiktų dar nerasta — sąrašas pildosi, kai kamera juos pamato</translation>
    </message>
</context>
<context>
    <name>OsKeyboard</name>
    <message>
        <source>Keys cannot reach other applications: %1</source>
        <translation>Klavišai negali pasiekti kitų programų: %1</translation>
    </message>
    <message>
        <source>Keys go to the application that has the focus (%1)</source>
        <translation>Klavišai siunčiami į aktyvią programą (%1)</translation>
    </message>
</context>
<context>
    <name>PocketSphinx</name>
    <message>
        <source> (note: %1)</source>
        <translation> (pastaba: %1)</translation>
    </message>
</context>
<context>
    <name>QCommandLineParser</name>
    <message>
        <source>Displays help on commandline options.</source>
        <translation>Parodo komandinės eilutės parinkčių žinyną.</translation>
    </message>
    <message>
        <source>Displays help including Qt specific options.</source>
        <translation>Parodo žinyną kartu su Qt parinktimis.</translation>
    </message>
    <message>
        <source>Displays version information.</source>
        <translation>Parodo versijos informaciją.</translation>
    </message>
    <message>
        <source>Usage: %1</source>
        <translation>Naudojimas: %1</translation>
    </message>
    <message>
        <source>Options:</source>
        <translation>Parinktys:</translation>
    </message>
    <message>
        <source>Arguments:</source>
        <translation>Argumentai:</translation>
    </message>
    <message>
        <source>[options]</source>
        <translation>[parinktys]</translation>
    </message>
    <message>
        <source>Unknown option &apos;%1&apos;.</source>
        <translation>Nežinoma parinktis „%1“.</translation>
    </message>
    <message>
        <source>Unknown options: %1.</source>
        <translation>Nežinomos parinktys: %1.</translation>
    </message>
    <message>
        <source>Missing value after &apos;%1&apos;.</source>
        <translation>Po „%1“ trūksta reikšmės.</translation>
    </message>
    <message>
        <source>Unexpected value after &apos;%1&apos;.</source>
        <translation>Netikėta reikšmė po „%1“.</translation>
    </message>
</context>
<context>
    <name>QPlatformTheme</name>
    <message>
        <source>OK</source>
        <translation>Gerai</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Įrašyti</translation>
    </message>
    <message>
        <source>Save All</source>
        <translation>Įrašyti viską</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Atverti</translation>
    </message>
    <message>
        <source>&amp;Yes</source>
        <translation>&amp;Taip</translation>
    </message>
    <message>
        <source>Yes to &amp;All</source>
        <translation>Taip &amp;visiems</translation>
    </message>
    <message>
        <source>&amp;No</source>
        <translation>&amp;Ne</translation>
    </message>
    <message>
        <source>N&amp;o to All</source>
        <translation>Ne visi&amp;ems</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Nutraukti</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>Kartoti</translation>
    </message>
    <message>
        <source>Ignore</source>
        <translation>Nepaisyti</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Užverti</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Atsisakyti</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Atmesti</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Žinynas</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Taikyti</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Atstatyti</translation>
    </message>
    <message>
        <source>Restore Defaults</source>
        <translation>Atkurti numatytąsias</translation>
    </message>
</context>
<context>
    <name>ScanPaused</name>
    <message>
        <source>Scanning paused — select to start again</source>
        <translation>Skenavimas sustabdytas — pasirinkite, kad pradėtumėte iš naujo</translation>
    </message>
</context>
<context>
    <name>UiText</name>
    <message>
        <source>cannot create %1</source>
        <translation>negalima sukurti %1</translation>
    </message>
    <message>
        <source>cannot copy %1 to %2: %3</source>
        <translation>negalima nukopijuoti %1 į %2: %3</translation>
    </message>
    <message>
        <source>cannot rename %1 to %2</source>
        <translation>negalima pervadinti %1 į %2</translation>
    </message>
</context>
<context>
    <name>YesNoSelector</name>
    <message>
        <source>Yes</source>
        <translation>Taip</translation>
    </message>
    <message>
        <source>No</source>
        <translation>Ne</translation>
    </message>
</context>
<context>
    <name>quadrobot</name>
    <message>
        <source>Main configuration file.</source>
        <translation>Pagrindinis konfigūracijos failas.</translation>
    </message>
    <message>
        <source>Main configuration file (default: %1, copied from the shipped defaults on the first run).</source>
        <translation>Pagrindinis konfigūracijos failas (numatytasis: %1; pirmą kartą paleidus nukopijuojamas iš pateiktų numatytųjų nustatymų).</translation>
    </message>
    <message>
        <source>Quadrobot: a multifunctional user interface for assistive devices</source>
        <translation>Quadrobot: daugiafunkcė pagalbinių įrenginių naudotojo sąsaja</translation>
    </message>
    <message>
        <source>Screen id to start on.</source>
        <translation>Ekrano, nuo kurio pradėti, id.</translation>
    </message>
    <message>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>Folder for the session log and event stream.</source>
        <translation>Seanso žurnalo ir įvykių srauto aplankas.</translation>
    </message>
    <message>
        <source>Save a PNG after every screen change and selection into DIR.</source>
        <translation>Po kiekvieno ekrano pakeitimo ir pasirinkimo įrašyti PNG vaizdą į aplanką DIR.</translation>
    </message>
    <message>
        <source>Quit after SECONDS (demos, tests).</source>
        <translation>Baigti darbą po SECONDS sekundžių (demonstracijos, testai).</translation>
    </message>
    <message>
        <source>Print the time from start to the first rendered frame and quit (start-up benchmark).</source>
        <translation>Išspausdinti laiką nuo paleidimo iki pirmo nupiešto kadro ir baigti (paleidimo trukmės matavimas).</translation>
    </message>
    <message>
        <source>Tell the Quadrobot running with --config FILE to re-read it, print its answer and exit (0: applied, 1: refused, 2: no such app running).</source>
        <translation>Liepti su --config FILE veikiančiai Quadrobot programai iš naujo perskaityti failą, išspausdinti jos atsakymą ir baigti (0: pritaikyta, 1: atsisakyta, 2: tokia programa neveikia).</translation>
    </message>
    <message>
        <source>Interface language: auto (the system&apos;s), en or lt; overrides the configuration&apos;s.</source>
        <translation>Sąsajos kalba: auto (sistemos), en arba lt; nustelbia konfigūracijoje nurodytą.</translation>
    </message>
    <message>
        <source>Show the window at WxH pixels instead of full screen (screenshots, tests).</source>
        <translation>Rodyti langą WxH pikselių dydžio, o ne per visą ekraną (ekrano kopijoms, testams).</translation>
    </message>
    <message>
        <source>the app runs without a configuration file (built-in safe settings); nothing can be saved</source>
        <translation>programa veikia be konfigūracijos failo (įtaisytieji saugūs nustatymai); nieko negalima įrašyti</translation>
    </message>
    <message>
        <source>%1: there is no handler with id &quot;%2&quot;</source>
        <translation>%1: nėra įrenginio, kurio id „%2“</translation>
    </message>
    <message>
        <source>the changed configuration is not valid</source>
        <translation>pakeista konfigūracija netinkama</translation>
    </message>
</context>
<context>
    <name>quadrobot-desktop-bench</name>
    <message>
        <source>Latency and task benchmark of typing and pointing in other applications (docs/benchmarks.md).</source>
        <translation>Rašymo ir žymeklio valdymo kitose programose delsos ir užduočių matavimas (docs/benchmarks.md).</translation>
    </message>
    <message>
        <source>Start Xvfb -noreset for the run.</source>
        <translation>Matavimui paleisti Xvfb -noreset.</translation>
    </message>
    <message>
        <source>Commands per latency row.</source>
        <translation>Komandų skaičius kiekvienoje delsos eilutėje.</translation>
    </message>
</context>
<context>
    <name>quadrobot-predict-eval</name>
    <message>
        <source>Evaluates word prediction as in thesis 5.6: one line per configuration with TPOC=&lt;value&gt;%; --table emits tables 5.6 and/or 5.7.</source>
        <translation>Įvertina žodžių spėjimą kaip disertacijos 5.6 skyriuje: po vieną eilutę kiekvienai konfigūracijai su TPOC=&lt;reikšmė&gt;%; --table išveda 5.6 ir (arba) 5.7 lenteles.</translation>
    </message>
    <message>
        <source>Model to evaluate (default: train a specialized one from --corpus).</source>
        <translation>Vertinamas modelis (numatytasis: apmokyti specializuotą pagal --corpus).</translation>
    </message>
    <message>
        <source>Test corpus; also the training corpus for --folds and --table.</source>
        <translation>Testavimo tekstynas; su --folds ir --table jis ir mokymo tekstynas.</translation>
    </message>
    <message>
        <source>Words offered at a time.</source>
        <translation>Kiek žodžių siūloma vienu metu.</translation>
    </message>
    <message>
        <source>N-gram order; context is up to N-1 preceding words.</source>
        <translation>N-gramų eilė; kontekstas – iki N-1 ankstesnių žodžių.</translation>
    </message>
    <message>
        <source>Train on K-1 folds, test on the held-out one (0: test on training).</source>
        <translation>Mokyti su K-1 dalimis, testuoti su atidėtąja (0: testuoti su mokymo duomenimis).</translation>
    </message>
    <message>
        <source>quadrobot, presage or both.</source>
        <translation>quadrobot, presage arba abu.</translation>
    </message>
    <message>
        <source>With --folds or without --model: standard, adapted or specialized.</source>
        <translation>Su --folds arba be --model: standard, adapted arba specialized.</translation>
    </message>
    <message>
        <source>Presage&apos;s standard model.</source>
        <translation>Standartinis Presage modelis.</translation>
    </message>
    <message>
        <source>Word list for unknown words (quadrobot engine); empty for none.</source>
        <translation>Nežinomų žodžių sąrašas (quadrobot variklis); tuščia – be jo.</translation>
    </message>
    <message>
        <source>Learn each test sentence after it was typed (online learning).</source>
        <translation>Išmokti kiekvieną testo sakinį jį surinkus (mokymasis darbo metu).</translation>
    </message>
    <message>
        <source>Weight of the standard model in the quadrobot engine.</source>
        <translation>Standartinio modelio svoris quadrobot variklyje.</translation>
    </message>
    <message>
        <source>Kneser-Ney discount D of the quadrobot engine.</source>
        <translation>quadrobot variklio Kneser-Ney nuolaida D.</translation>
    </message>
    <message>
        <source>Least share of the learned counts in the domain estimate.</source>
        <translation>Mažiausia išmoktų dažnių dalis srities įvertyje.</translation>
    </message>
    <message>
        <source>Standard-model words scored per prefix (0: all).</source>
        <translation>Kiek standartinio modelio žodžių įvertinama kiekvienam priešdėliui (0: visi).</translation>
    </message>
    <message>
        <source>General model of the quadrobot engine (ARPA or Sphinx .lm.bin), as the TextHandler&apos;s generalModel; empty: the standard model.</source>
        <translation>Bendrasis quadrobot variklio modelis (ARPA arba Sphinx .lm.bin), kaip TextHandler parametras generalModel; tuščia – standartinis modelis.</translation>
    </message>
    <message>
        <source>Choose --general-weight and --discount per fold by K-fold cross-validation inside the training folds (nested; needs --folds).</source>
        <translation>Parinkti --general-weight ir --discount kiekvienai daliai K dalių kryžminiu patikrinimu mokymo dalyse (įdėtinis; reikia --folds).</translation>
    </message>
    <message>
        <source>Write one TSV line per tested word to FILE (analysis).</source>
        <translation>Kiekvienam testuotam žodžiui įrašyti po TSV eilutę į FILE (analizei).</translation>
    </message>
    <message>
        <source>Offer words again that were passed over for the same word.</source>
        <translation>Vėl siūlyti žodžius, kurie tam pačiam žodžiui jau buvo praleisti.</translation>
    </message>
    <message>
        <source>Emit table 5.6, 5.7 or all (every cell trained on --corpus).</source>
        <translation>Išvesti 5.6, 5.7 lentelę arba visas (kiekvienas langelis apmokytas su --corpus).</translation>
    </message>
    <message>
        <source>Evaluate the TextHandler this configuration file loads (with --language; default: the shipped configuration).</source>
        <translation>Įvertinti TextHandler, kurį įkelia šis konfigūracijos failas (su --language; numatytasis – pateikiama konfigūracija).</translation>
    </message>
    <message>
        <source>Interface language for --config: en or lt.</source>
        <translation>Sąsajos kalba su --config: en arba lt.</translation>
    </message>
    <message>
        <source>With --config: config (as configured), yes or no.</source>
        <translation>Su --config: config (kaip sukonfigūruota), yes arba no.</translation>
    </message>
    <message>
        <source>With --config: replace the configured interpolation weights.</source>
        <translation>Su --config: pakeisti sukonfigūruotus interpoliacijos svorius.</translation>
    </message>
    <message>
        <source>With --config: replace the configured topic.</source>
        <translation>Su --config: pakeisti sukonfigūruotą temą.</translation>
    </message>
    <message>
        <source>With --config: development text TOPIC=FILE (repeatable), cross-validated with --folds; each fold trains topic TOPIC on the other folds of FILE.</source>
        <translation>Su --config: kūrimo tekstas TEMA=FAILAS (galima kartoti), kryžmiškai tikrinamas su --folds; kiekviena dalis apmoko temą TEMA likusiomis FAILO dalimis.</translation>
    </message>
    <message>
        <source>With --dev: choose the interpolation weights by EM on the held-out folds and show the TPOC they give.</source>
        <translation>Su --dev: parinkti interpoliacijos svorius EM algoritmu pagal atidėtas dalis ir parodyti gaunamą TPOC.</translation>
    </message>
    <message>
        <source>General-model words proposed with nothing typed (0: none).</source>
        <translation>Bendrojo modelio žodžiai, siūlomi dar nieko neįvedus (0 – nesiūlyti).</translation>
    </message>
    <message>
        <source>Most frequent topic words proposed with nothing typed.</source>
        <translation>Dažniausi temos žodžiai, siūlomi dar nieko neįvedus.</translation>
    </message>
    <message>
        <source>Rank candidates by probability times the letters they save to this power (0: by probability alone).</source>
        <translation>Rikiuoti kandidatus pagal tikimybę, padaugintą iš sutaupomų raidžių skaičiaus, pakelto šiuo laipsniu (0 – tik pagal tikimybę).</translation>
    </message>
    <message>
        <source>With --config: type on this keyboard layout (letters it lacks are typed without their diacritics).</source>
        <translation>Su --config: rašyti šiuo klaviatūros išdėstymu (raidės, kurių jame nėra, rašomos be diakritinių ženklų).</translation>
    </message>
</context>
<context>
    <name>quadrobot-probe</name>
    <message>
        <source>Load the handlers of this configuration.</source>
        <translation>Įkelti šios konfigūracijos įrenginius.</translation>
    </message>
    <message>
        <source>Load one handler of this plugin.</source>
        <translation>Įkelti vieną šio papildinio įrenginį.</translation>
    </message>
    <message>
        <source>Instance id (--plugin).</source>
        <translation>Egzemplioriaus id (--plugin).</translation>
    </message>
    <message>
        <source>A parameter of --plugin (repeatable).</source>
        <translation>--plugin parametras (galima kartoti).</translation>
    </message>
    <message>
        <source>Fuser plugin (--plugin; default NaiveFuser).</source>
        <translation>Jungtuvo papildinys (--plugin; numatytasis NaiveFuser).</translation>
    </message>
    <message>
        <source>Stop after SECONDS.</source>
        <translation>Sustoti po SECONDS sekundžių.</translation>
    </message>
    <message>
        <source>List the installed plugins and their parameters as JSON, then exit.</source>
        <translation>Išvardyti įdiegtus papildinius ir jų parametrus JSON formatu ir baigti.</translation>
    </message>
</context>
<context>
    <name>quadrobot-report</name>
    <message>
        <source>Folder (searched recursively) or events-*.jsonl file; repeatable.</source>
        <translation>Aplankas (ieškoma ir poaplankiuose) arba events-*.jsonl failas; galima kartoti.</translation>
    </message>
    <message>
        <source>Only events at or after this ISO-8601 time.</source>
        <translation>Tik įvykiai nuo šio ISO-8601 laiko.</translation>
    </message>
    <message>
        <source>Only events at or before this ISO-8601 time.</source>
        <translation>Tik įvykiai iki šio ISO-8601 laiko.</translation>
    </message>
    <message>
        <source>Task definitions (JSON, docs/report.md).</source>
        <translation>Užduočių aprašai (JSON, docs/report.md).</translation>
    </message>
    <message>
        <source>Output folder.</source>
        <translation>Išvesties aplankas.</translation>
    </message>
    <message>
        <source>Seconds after a selection in which an undo marks it an error.</source>
        <translation>Per kiek sekundžių po pasirinkimo atšaukimas jį pažymi klaida.</translation>
    </message>
</context>
<context>
    <name>quadrobot-settings</name>
    <message>
        <source>Configure Quadrobot for a patient.</source>
        <translation>Quadrobot nustatymas pacientui.</translation>
    </message>
    <message>
        <source>Edit this configuration file.</source>
        <translation>Redaguoti šį konfigūracijos failą.</translation>
    </message>
    <message>
        <source>Edit this patient&apos;s profile.</source>
        <translation>Redaguoti šio paciento profilį.</translation>
    </message>
    <message>
        <source>Profiles folder (default: %1).</source>
        <translation>Profilių aplankas (numatytasis: %1).</translation>
    </message>
    <message>
        <source>Text size in points (large for low vision).</source>
        <translation>Teksto dydis taškais (didelis silpnaregiams).</translation>
    </message>
    <message>
        <source>Save a PNG of every page to DIR and exit.</source>
        <translation>Įrašyti kiekvieno puslapio PNG vaizdą į DIR ir baigti.</translation>
    </message>
    <message>
        <source>Language of Settings itself: auto (the system&apos;s), en or lt.</source>
        <translation>Pačių Nustatymų kalba: auto (sistemos), en arba lt.</translation>
    </message>
</context>
<context>
    <name>quadrobot-speech-train</name>
    <message>
        <source>cannot record: %1. Nothing was written. Connect a microphone (or name it with --device), or record with arecord -f S16_LE -r 16000 -c 1 and give the file as --input FILE.</source>
        <translation>negalima įrašyti: %1. Niekas neįrašyta. Prijunkite mikrofoną (arba nurodykite jį su --device) arba įrašykite su arecord -f S16_LE -r 16000 -c 1 ir pateikite failą kaip --input FILE.</translation>
    </message>
    <message>
        <source>cannot record: %1</source>
        <translation>negalima įrašyti: %1</translation>
    </message>
    <message>
        <source>Choose PocketSphinx keyword thresholds from this user&apos;s recordings and write them into the configuration.</source>
        <translation>Parinkti PocketSphinx raktinių žodžių slenksčius pagal šio naudotojo įrašus ir įrašyti juos į konfigūraciją.</translation>
    </message>
    <message>
        <source>configuration file</source>
        <translation>konfigūracijos failas</translation>
    </message>
    <message>
        <source>id of the PocketSphinx handler (default: the first)</source>
        <translation>PocketSphinx įrenginio id (numatytasis: pirmasis)</translation>
    </message>
    <message>
        <source>recordings of one keyword, one utterance per file</source>
        <translation>vieno raktinio žodžio įrašai, po vieną ištarimą faile</translation>
    </message>
    <message>
        <source>recordings of the user&apos;s non-keyword speech</source>
        <translation>naudotojo įprastos kalbos (ne raktinių žodžių) įrašai</translation>
    </message>
    <message>
        <source>no recordings yet: use espeak-ng voices and the shared real recordings</source>
        <translation>įrašų dar nėra: naudoti espeak-ng balsus ir bendrus tikrus įrašus</translation>
    </message>
    <message>
        <source>shared data folder (--synthetic)</source>
        <translation>bendrų duomenų aplankas (--synthetic)</translation>
    </message>
    <message>
        <source>--synthetic: reuse the corpus the bench kept in DIR</source>
        <translation>--synthetic: pakartotinai naudoti tekstyną, kurį matavimo programa paliko aplanke DIR</translation>
    </message>
    <message>
        <source>method enrolled: keep the samples as this user&apos;s keyword templates</source>
        <translation>metodas enrolled: išsaugoti pavyzdžius kaip šio naudotojo raktinių žodžių šablonus</translation>
    </message>
    <message>
        <source>--enrol: template file to write (default: beside the configuration, &lt;handler id&gt;-templates.json)</source>
        <translation>--enrol: rašomas šablonų failas (numatytasis: šalia konfigūracijos, &lt;įrenginio id&gt;-templates.json)</translation>
    </message>
    <message>
        <source>print, do not write</source>
        <translation>tik išspausdinti, nerašyti</translation>
    </message>
    <message>
        <source>record takes of a keyword from the microphone into FOLDER (NN.wav, after the takes already there)</source>
        <translation>įrašyti raktinio žodžio ištarimus iš mikrofono į aplanką FOLDER (NN.wav, po jau esančių)</translation>
    </message>
    <message>
        <source>--record: takes per keyword (1..99)</source>
        <translation>--record: ištarimų kiekvienam raktiniam žodžiui (1..99)</translation>
    </message>
    <message>
        <source>--record: part of the microphone&apos;s name (default: the system&apos;s)</source>
        <translation>--record: mikrofono pavadinimo dalis (numatytasis: sistemos)</translation>
    </message>
    <message>
        <source>--record: cut the takes from this recording (WAV, or 16 kHz raw) instead of the microphone</source>
        <translation>--record: iškirpti ištarimus iš šio įrašo (WAV arba 16 kHz raw), o ne iš mikrofono</translation>
    </message>
    <message>
        <source>give --config FILE</source>
        <translation>nurodykite --config FILE</translation>
    </message>
    <message>
        <source>--input, --device and --takes go with --record KEYWORD=FOLDER</source>
        <translation>--input, --device ir --takes naudojami su --record KEYWORD=FOLDER</translation>
    </message>
    <message>
        <source>--record records this user; it does not go with --synthetic</source>
        <translation>--record įrašo šį naudotoją; jo negalima naudoti su --synthetic</translation>
    </message>
    <message>
        <source>--enrol needs --config FILE (the configuration to enrol into)</source>
        <translation>--enrol reikia --config FILE (konfigūracijos, į kurią įrašyti šablonus)</translation>
    </message>
    <message>
        <source>--enrol needs the user&apos;s ordinary speech (--background PATH), without it no maximum can be shown to be safe; record it first (docs/speech.md)</source>
        <translation>--enrol reikia naudotojo įprastos kalbos (--background PATH): be jos negalima parodyti, kad riba saugi; pirmiausia ją įrašykite (docs/speech.md)</translation>
    </message>
    <message>
        <source>give --input FILE or --device NAME, not both</source>
        <translation>nurodykite --input FILE arba --device NAME, ne abu</translation>
    </message>
    <message>
        <source>%1: no PocketSphinx handler%2</source>
        <translation>%1: nėra PocketSphinx įrenginio%2</translation>
    </message>
    <message>
        <source> with id &quot;%1&quot;</source>
        <translation> su id &quot;%1&quot;</translation>
    </message>
    <message>
        <source>--takes %1: give a number of takes from 1 to %2</source>
        <translation>--takes %1: nurodykite ištarimų skaičių nuo 1 iki %2</translation>
    </message>
    <message>
        <source>--record %1: give KEYWORD=FOLDER</source>
        <translation>--record %1: nurodykite KEYWORD=FOLDER</translation>
    </message>
    <message>
        <source>--record %1: &quot;%2&quot; is not a keyword of the handler</source>
        <translation>--record %1: &quot;%2&quot; nėra šio įrenginio raktinis žodis</translation>
    </message>
    <message>
        <source>--enrol needs this user&apos;s own recordings (--sample, --background), not --synthetic</source>
        <translation>--enrol reikia paties naudotojo įrašų (--sample, --background), ne --synthetic</translation>
    </message>
    <message>
        <source>--sample %1: &quot;%2&quot; is not a keyword of the handler</source>
        <translation>--sample %1: &quot;%2&quot; nėra šio įrenginio raktinis žodis</translation>
    </message>
    <message>
        <source>no keyword samples (--sample KEYWORD=PATH or --synthetic)</source>
        <translation>nėra raktinių žodžių pavyzdžių (--sample KEYWORD=PATH arba --synthetic)</translation>
    </message>
    <message>
        <source>no non-keyword speech (--background PATH): without it no threshold can be shown to be safe</source>
        <translation>nėra įprastos kalbos įrašų (--background PATH): be jų negalima parodyti, kad slenkstis saugus</translation>
    </message>
    <message>
        <source>take %1 of &quot;%2&quot;</source>
        <translation>„%2“ įrašas %1</translation>
    </message>
    <message>
        <source>take %1 of &quot;%2&quot; (%3)</source>
        <translation>„%2“ įrašas %1 (%3)</translation>
    </message>
    <message>
        <source>%1 does not sound like the others: record it again</source>
        <translation>%1 skamba ne taip kaip kiti: įrašykite jį iš naujo</translation>
    </message>
    <message>
        <source>%1 sounds more like &quot;%2&quot; than like &quot;%3&quot;: record it again</source>
        <translation>%1 skamba labiau kaip „%2“ nei kaip „%3“: įrašykite jį iš naujo</translation>
    </message>
    <message>
        <source>%1 holds no single word after a pause (too long, too quiet or no pause before it): record it again</source>
        <translation>%1 neturi vieno žodžio po pauzės (per ilgas, per tylus arba prieš jį nėra pauzės): įrašykite jį iš naujo</translation>
    </message>
    <message numerus="yes">
        <source>&quot;%1&quot; needs %n more take(s) that sound like its others</source>
        <translation>
            <numerusform>„%1“ reikia dar %n įrašo, skambančio kaip kiti jo įrašai</numerusform>
            <numerusform>„%1“ reikia dar %n įrašų, skambančių kaip kiti jo įrašai</numerusform>
            <numerusform>„%1“ reikia dar %n įrašų, skambančių kaip kiti jo įrašai</numerusform>
        </translation>
    </message>
    <message>
        <source>&quot;%1&quot;: no recording is nearer to its other takes than the user&apos;s other speech; record more takes or choose a longer keyword</source>
        <translation>„%1“: nė vienas įrašas nėra artimesnis kitiems jo įrašams nei kita naudotojo kalba; įrašykite daugiau įrašų arba pasirinkite ilgesnį raktinį žodį</translation>
    </message>
    <message>
        <source>Every take sounds like the other takes of its keyword.</source>
        <translation>Kiekvienas įrašas skamba kaip kiti to paties raktinio žodžio įrašai.</translation>
    </message>
    <message>
        <source>Takes to check (listen to them; record again, then enrol again):</source>
        <translation>Įrašai, kuriuos reikia patikrinti (paklausykite jų; įrašykite iš naujo, tada vėl paleiskite --enrol):</translation>
    </message>
</context>
<context>
    <name>quadrobot-train-model</name>
    <message>
        <source>Trains an n-gram model in Presage&apos;s SQLite format from UTF-8 corpora, one statement per line. Without --base the model is specialized, with it adapted.</source>
        <translation>Apmoko n-gramų modelį Presage SQLite formatu iš UTF-8 tekstynų, po vieną sakinį eilutėje. Be --base modelis specializuotas, su juo – pritaikytas.</translation>
    </message>
    <message>
        <source>Training corpus (repeatable).</source>
        <translation>Mokymo tekstynas (galima kartoti).</translation>
    </message>
    <message>
        <source>N-gram order (1-8).</source>
        <translation>N-gramų eilė (1–8).</translation>
    </message>
    <message>
        <source>Model file to write.</source>
        <translation>Rašomas modelio failas.</translation>
    </message>
    <message>
        <source>Model whose counts are added (adapted model).</source>
        <translation>Modelis, kurio dažniai pridedami (pritaikytas modelis).</translation>
    </message>
</context>
<context>
    <name>quadrobot::About</name>
    <message>
        <source>A user interface for people with severe motor disabilities: switches, sip/puff, eye tracker, EEG headset, speech and auto-scan at the same time.</source>
        <translation>Naudotojo sąsaja žmonėms, turintiems sunkią judėjimo negalią: jungikliai, įkvėpimo ir iškvėpimo jungiklis, akių sekimo įrenginys, EEG lankas, kalba ir automatinis skenavimas – visi kartu.</translation>
    </message>
    <message>
        <source>Free software under the GNU General Public License, version 3 or (at your option) any later version.</source>
        <translation>Laisvoji programinė įranga, platinama pagal GNU bendrąją viešąją licenciją (GPL), 3-iąją arba (jūsų pasirinkimu) bet kurią vėlesnę versiją.</translation>
    </message>
    <message>
        <source>Pictures</source>
        <translation>Paveikslėliai</translation>
    </message>
    <message>
        <source>The pictures of the boards come from two open symbol sets, both under the Creative Commons Attribution-ShareAlike 4.0 licence (CC BY-SA 4.0):</source>
        <translation>Lentelių paveikslėliai paimti iš dviejų atvirų simbolių rinkinių, abu platinami pagal Creative Commons „Priskyrimas–Analogiškas platinimas 4.0“ licenciją (CC BY-SA 4.0):</translation>
    </message>
    <message>
        <source>The licences and the source of every picture are in the symbols folder of the configuration (symbols/README.md, symbols/symbols.csv).</source>
        <translation>Licencijos ir kiekvieno paveikslėlio šaltinis nurodyti konfigūracijos aplanke symbols (symbols/README.md, symbols/symbols.csv).</translation>
    </message>
</context>
<context>
    <name>quadrobot::AccessMethods</name>
    <message>
        <source>select again</source>
        <translation>pasirinkite dar kartą</translation>
    </message>
    <message>
        <source>move back</source>
        <translation>grįžkite atgal</translation>
    </message>
    <message>
        <source>Undo “%1”: %2</source>
        <extracomment>%1 the item or key that was selected, %2 &quot;move back&quot; or &quot;select again&quot;</extracomment>
        <translation>Atšaukti „%1“: %2</translation>
    </message>
</context>
<context>
    <name>quadrobot::Application</name>
    <message>
        <source>Screen &apos;%1&apos;: handler &apos;%2&apos; has no object list; the screen stays empty</source>
        <translation>Ekranas „%1“: įrenginys „%2“ neturi daiktų sąrašo; ekranas liks tuščias</translation>
    </message>
    <message>
        <source>%1 stopped responding while starting and was switched off. Everything else works (details in the session log).</source>
        <translation>%1 nustojo atsakinėti paleidžiamas ir buvo išjungtas. Visa kita veikia (išsamiau – seanso žurnale).</translation>
    </message>
    <message>
        <source>The usage log cannot be written (%1). Everything else keeps working; please tell the caregiver (is the disk full?).</source>
        <translation>Naudojimo žurnalo įrašyti nepavyksta (%1). Visa kita veikia toliau; praneškite slaugytojui (gal diskas pilnas?).</translation>
    </message>
    <message>
        <source>event stream: %1</source>
        <translation>įvykių srautas: %1</translation>
    </message>
    <message>
        <source>session log: %1</source>
        <translation>seanso žurnalas: %1</translation>
    </message>
    <message>
        <source>The configuration %1 cannot be used; running the built-in safe setup (Space/arrow keys and auto-scan). Your file was not changed.</source>
        <translation>Konfigūracijos %1 naudoti negalima; veikia įtaisytoji saugi sąranka (tarpo ir rodyklių klavišai bei automatinis skenavimas). Jūsų failas nepakeistas.</translation>
    </message>
    <message>
        <source>no screen can be shown: %1</source>
        <translation>negalima parodyti jokio ekrano: %1</translation>
    </message>
    <message>
        <source>its program is not installed</source>
        <translation>jo programa neįdiegta</translation>
    </message>
    <message>
        <source>its program would not load</source>
        <translation>jo programa neįsikelia</translation>
    </message>
    <message>
        <source>its settings are not valid</source>
        <translation>jo nustatymai netinkami</translation>
    </message>
    <message>
        <source>its program failed while starting</source>
        <translation>jo programa sutriko paleidžiama</translation>
    </message>
    <message>
        <source>its program stopped responding</source>
        <translation>jo programa nustojo atsakinėti</translation>
    </message>
    <message>
        <source>its program is broken</source>
        <translation>jo programa sugedusi</translation>
    </message>
    <message>
        <source>The device combiner %1 cannot be used: %2. Every device still works; their commands are passed on directly.</source>
        <translation>Įrenginių jungtuvo %1 naudoti negalima: %2. Visi įrenginiai veikia; jų komandos perduodamos tiesiogiai.</translation>
    </message>
    <message>
        <source>%1 cannot be used: %2. Please call the caregiver (details in the session log).</source>
        <translation>%1 naudoti negalima: %2. Pakvieskite slaugytoją (išsamiau – seanso žurnale).</translation>
    </message>
    <message>
        <source>%1 cannot be used: %2. Use %3 instead (details in the session log).</source>
        <translation>%1 naudoti negalima: %2. Naudokite %3 (išsamiau – seanso žurnale).</translation>
    </message>
    <message>
        <source>No input device could be started.</source>
        <translation>Nepavyko paleisti nė vieno įvesties įrenginio.</translation>
    </message>
    <message>
        <source>The changed configuration was not applied: %1. The previous configuration keeps working.</source>
        <translation>Pakeista konfigūracija nepritaikyta: %1. Toliau veikia ankstesnė konfigūracija.</translation>
    </message>
    <message>
        <source>%1: the configuration cannot be used</source>
        <translation>%1: konfigūracijos naudoti negalima</translation>
    </message>
    <message>
        <source>%1 reloaded: %2, %3, %4 kept, in %5 ms</source>
        <extracomment>%1 the configuration file, %2 &quot;3 devices&quot;, %3 &quot;5 screens&quot;, %4 &quot;2 typed characters&quot;</extracomment>
        <translation>%1 įkelta iš naujo: %2, %3, išsaugota: %4, per %5 ms</translation>
    </message>
    <message numerus="yes">
        <source>%n device(s)</source>
        <translation>
            <numerusform>%n įrenginys</numerusform>
            <numerusform>%n įrenginiai</numerusform>
            <numerusform>%n įrenginių</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n screen(s)</source>
        <translation>
            <numerusform>%n ekranas</numerusform>
            <numerusform>%n ekranai</numerusform>
            <numerusform>%n ekranų</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n typed character(s)</source>
        <translation>
            <numerusform>%n surinktas ženklas</numerusform>
            <numerusform>%n surinkti ženklai</numerusform>
            <numerusform>%n surinktų ženklų</numerusform>
        </translation>
    </message>
    <message>
        <source>Word prediction is off (%1); the keyboard works without it</source>
        <translation>Žodžių spėjimas išjungtas (%1); klaviatūra veikia ir be jo</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>No other input works now. Please call the caregiver; %1 keeps retrying.</source>
        <translation>Dabar neveikia joks kitas įvesties būdas. Pakvieskite slaugytoją; %1 vis bando prisijungti.</translation>
    </message>
    <message>
        <source>Keep going with %1; %2 keeps retrying.</source>
        <translation>Tęskite su %1; %2 vis bando prisijungti.</translation>
    </message>
    <message>
        <source>Auto-scan is on: select when your item is highlighted.</source>
        <translation>Įjungtas automatinis skenavimas: pasirinkite, kai paryškinamas jūsų elementas.</translation>
    </message>
    <message>
        <source>Auto-scan could not be switched on: %1</source>
        <translation>Nepavyko įjungti automatinio skenavimo: %1</translation>
    </message>
</context>
<context>
    <name>quadrobot::Commands</name>
    <message>
        <source>keywords: &quot;%1&quot; is not KEYWORD=COMMAND (commands: moveForward, moveBackward, selectCurrent)</source>
        <translation>keywords: &quot;%1&quot; nėra RAKTINIS_ŽODIS=KOMANDA (komandos: moveForward, moveBackward, selectCurrent)</translation>
    </message>
    <message>
        <source>keywords: &quot;%1&quot;: a spoken word cannot give screen coordinates</source>
        <translation>keywords: &quot;%1&quot;: ištartas žodis negali nurodyti ekrano koordinačių</translation>
    </message>
    <message>
        <source>keywords: &quot;%1&quot; is listed twice</source>
        <translation>keywords: &quot;%1&quot; nurodytas du kartus</translation>
    </message>
    <message>
        <source>keywords: no keyword given (e.g. &quot;next=moveForward, ok=selectCurrent&quot;)</source>
        <translation>keywords: nenurodytas nė vienas raktinis žodis (pvz., &quot;next=moveForward, ok=selectCurrent&quot;)</translation>
    </message>
</context>
<context>
    <name>quadrobot::Config</name>
    <message>
        <source>&lt;%1&gt; needs a &quot;%2&quot; attribute</source>
        <translation>&lt;%1&gt; reikia atributo &quot;%2&quot;</translation>
    </message>
    <message>
        <source>%1=&quot;%2&quot;: expected a whole number from %3 to %4</source>
        <translation>%1=&quot;%2&quot;: turi būti sveikasis skaičius nuo %3 iki %4</translation>
    </message>
    <message>
        <source>%1=&quot;%2&quot;: expected true or false</source>
        <translation>%1=&quot;%2&quot;: turi būti true arba false</translation>
    </message>
    <message>
        <source>%1=&quot;%2&quot;: expected a colour such as #ffd400</source>
        <translation>%1=&quot;%2&quot;: turi būti spalva, pvz., #ffd400</translation>
    </message>
    <message>
        <source>&lt;%1&gt; is not known here; kept as it is</source>
        <translation>&lt;%1&gt; čia nežinomas; paliktas koks yra</translation>
    </message>
    <message>
        <source>parameter &quot;%1&quot; is set twice</source>
        <translation>parametras &quot;%1&quot; nustatytas du kartus</translation>
    </message>
    <message>
        <source>expected the root element &lt;quadrobot&gt;, found &lt;%1&gt;</source>
        <translation>šakninis elementas turi būti &lt;quadrobot&gt;, rastas &lt;%1&gt;</translation>
    </message>
    <message>
        <source>version %1 is newer than this program understands (%2)</source>
        <translation>versija %1 naujesnė, nei ši programa supranta (%2)</translation>
    </message>
    <message>
        <source>level=&quot;%1&quot;: expected one of %2</source>
        <translation>level=&quot;%1&quot;: turi būti vienas iš %2</translation>
    </message>
    <message>
        <source>viewer: &quot;%1&quot; is not a log type</source>
        <translation>viewer: &quot;%1&quot; nėra žurnalo įrašo tipas</translation>
    </message>
    <message>
        <source>theme=&quot;%1&quot;: expected default or high-contrast</source>
        <translation>theme=&quot;%1&quot;: turi būti default arba high-contrast</translation>
    </message>
    <message>
        <source>handler id &quot;%1&quot; is used twice; give each instance its own id=&quot;...&quot;</source>
        <translation>įrenginio id &quot;%1&quot; naudojamas du kartus; kiekvienam egzemplioriui duokite savo id=&quot;...&quot;</translation>
    </message>
    <message>
        <source>no &lt;handlers&gt;&lt;handler .../&gt;&lt;/handlers&gt;: the patient would have no way to control the screen</source>
        <translation>nėra &lt;handlers&gt;&lt;handler .../&gt;&lt;/handlers&gt;: pacientas neturėtų kaip valdyti ekrano</translation>
    </message>
    <message>
        <source>no &lt;fuser&gt;; using NaiveFuser</source>
        <translation>nėra &lt;fuser&gt;; naudojamas NaiveFuser</translation>
    </message>
    <message>
        <source>no &lt;screens&gt;: nothing to show</source>
        <translation>nėra &lt;screens&gt;: nėra ką rodyti</translation>
    </message>
    <message>
        <source>screen id &quot;%1&quot; is used twice</source>
        <translation>ekrano id &quot;%1&quot; naudojamas du kartus</translation>
    </message>
    <message>
        <source>start=&quot;%1&quot;: there is no screen with that id</source>
        <translation>start=&quot;%1&quot;: ekrano tokiu id nėra</translation>
    </message>
    <message>
        <source>&lt;screens&gt; has no &lt;screen&gt;</source>
        <translation>&lt;screens&gt; neturi nė vieno &lt;screen&gt;</translation>
    </message>
    <message>
        <source>&lt;%1&gt; is not known in a list; kept as it is</source>
        <translation>&lt;%1&gt; sąraše nežinomas; paliktas koks yra</translation>
    </message>
    <message>
        <source>image &quot;%1&quot; does not exist; the name is shown instead</source>
        <translation>paveikslėlio &quot;%1&quot; nėra; vietoj jo rodomas pavadinimas</translation>
    </message>
    <message>
        <source>item &quot;%1&quot; has both a sub-list and next=&quot;%2&quot;</source>
        <translation>elementas &quot;%1&quot; turi ir posąrašį, ir next=&quot;%2&quot;</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Atgal</translation>
    </message>
    <message>
        <source>expected the root element &lt;list&gt;, found &lt;%1&gt;</source>
        <translation>šakninis elementas turi būti &lt;list&gt;, rastas &lt;%1&gt;</translation>
    </message>
    <message>
        <source>the list has no &lt;item&gt;</source>
        <translation>sąraše nėra nė vieno &lt;item&gt;</translation>
    </message>
    <message>
        <source>rows=%1 x columns=%2 cannot hold %3 items</source>
        <translation>rows=%1 x columns=%2 netelpa %3 elementai</translation>
    </message>
    <message>
        <source>language=&quot;%1&quot;: expected auto or one of %2; the system&apos;s language is used</source>
        <translation>language=&quot;%1&quot;: turi būti auto arba viena iš %2; naudojama sistemos kalba</translation>
    </message>
</context>
<context>
    <name>quadrobot::ControlChannel</name>
    <message>
        <source>another running Quadrobot already answers for %1 (%2)</source>
        <translation>už %1 jau atsako kita veikianti Quadrobot programa (%2)</translation>
    </message>
    <message>
        <source>cannot open the command channel %1: %2</source>
        <translation>negalima atverti komandų kanalo %1: %2</translation>
    </message>
    <message>
        <source>unknown command &quot;%1&quot; (known: reload, quit)</source>
        <translation>nežinoma komanda &quot;%1&quot; (žinomos: reload, quit)</translation>
    </message>
    <message>
        <source>no running Quadrobot uses %1</source>
        <translation>nė viena veikianti Quadrobot programa nenaudoja %1</translation>
    </message>
    <message>
        <source>no running Quadrobot uses %1 (%2)</source>
        <translation>nė viena veikianti Quadrobot programa nenaudoja %1 (%2)</translation>
    </message>
    <message>
        <source>the running Quadrobot did not answer within %1 ms</source>
        <translation>veikianti Quadrobot programa neatsakė per %1 ms</translation>
    </message>
</context>
<context>
    <name>quadrobot::CustomList</name>
    <message>
        <source>%1: CustomList item &quot;%2&quot; needs %3 from 0 to 1 (a fraction of the background), found &quot;%4&quot;</source>
        <translation>%1: CustomList elementui &quot;%2&quot; reikia %3 nuo 0 iki 1 (fono dalis), rasta &quot;%4&quot;</translation>
    </message>
    <message>
        <source>%1: background &quot;%2&quot; does not exist</source>
        <translation>%1: fono &quot;%2&quot; nėra</translation>
    </message>
</context>
<context>
    <name>quadrobot::DeviceHealth</name>
    <message>
        <source>starting</source>
        <translation>paleidžiamas</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>prijungtas</translation>
    </message>
    <message>
        <source>poor signal</source>
        <translation>silpnas signalas</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>atsijungė</translation>
    </message>
    <message>
        <source>unavailable</source>
        <translation>nepasiekiamas</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>nežinoma</translation>
    </message>
</context>
<context>
    <name>quadrobot::DeviceSetupScreen</name>
    <message>
        <source>The device &quot;%1&quot; is not running, so it cannot be set up here.</source>
        <translation>Įrenginys „%1“ neveikia, todėl jo čia sąrankos atlikti negalima.</translation>
    </message>
    <message>
        <source>The device &quot;%1&quot; has no set-up screen.</source>
        <translation>Įrenginys „%1“ neturi sąrankos ekrano.</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Atgal</translation>
    </message>
    <message>
        <source>Saved into the configuration: %1</source>
        <translation>Įrašyta į konfigūraciją: %1</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Neįrašyta: %1</translation>
    </message>
    <message>
        <source>this screen cannot save</source>
        <translation>šis ekranas negali įrašyti</translation>
    </message>
</context>
<context>
    <name>quadrobot::EventLog</name>
    <message>
        <source>cannot write the event log %1: %2</source>
        <translation>negalima rašyti įvykių žurnalo %1: %2</translation>
    </message>
</context>
<context>
    <name>quadrobot::EyeTribe</name>
    <message>
        <source>host is empty</source>
        <translation>nenurodytas kompiuteris (host)</translation>
    </message>
    <message>
        <source>port %1 is not a TCP port</source>
        <translation>%1 nėra TCP prievadas</translation>
    </message>
    <message>
        <source>blinkMin (%1 ms) must be shorter than blinkMax (%2 ms)</source>
        <translation>blinkMin (%1 ms) turi būti trumpesnis už blinkMax (%2 ms)</translation>
    </message>
    <message>
        <source>smoothing must be at least 0 and below 1</source>
        <translation>smoothing turi būti ne mažesnis už 0 ir mažesnis už 1</translation>
    </message>
    <message>
        <source>calibration interrupted: %1</source>
        <translation>kalibravimas nutrauktas: %1</translation>
    </message>
    <message>
        <source>calibration needs at least %1 points</source>
        <translation>kalibravimui reikia bent %1 taškų</translation>
    </message>
    <message>
        <source>calibration needs a connected tracker server</source>
        <translation>kalibravimui reikia prijungto sekimo serverio</translation>
    </message>
    <message>
        <source>calibration result unreadable</source>
        <translation>kalibravimo rezultato neįmanoma perskaityti</translation>
    </message>
    <message>
        <source>the server sent no calibration result</source>
        <translation>serveris neatsiuntė kalibravimo rezultato</translation>
    </message>
    <message>
        <source>Look at the dot (%1 of %2)</source>
        <translation>Žiūrėkite į tašką (%1 iš %2)</translation>
    </message>
    <message>
        <source>Calibration %1; %2 point(s) should be repeated</source>
        <translation>Kalibravimas: %1; pakartotini taškai: %2</translation>
    </message>
    <message>
        <source>Calibration starting</source>
        <translation>Pradedamas kalibravimas</translation>
    </message>
    <message>
        <source>Calibration cancelled; the previous calibration is kept</source>
        <translation>Kalibravimas atšauktas; paliktas ankstesnis kalibravimas</translation>
    </message>
    <message>
        <source>retrying in %1 s</source>
        <translation>bandoma vėl po %1 s</translation>
    </message>
    <message>
        <source>EyeTribe: connection to the tracker server lost (%1) — %2</source>
        <translation>EyeTribe: nutrūko ryšys su sekimo serveriu (%1) — %2</translation>
    </message>
    <message>
        <source>EyeTribe: no tracker server at %1 (%2) — start EyeTribe Server; %3</source>
        <translation>EyeTribe: adresu %1 sekimo serverio nėra (%2) — paleiskite EyeTribe Server; %3</translation>
    </message>
    <message>
        <source>EyeTribe: connecting to %1</source>
        <translation>EyeTribe: jungiamasi prie %1</translation>
    </message>
    <message>
        <source>EyeTribe: cannot replay %1</source>
        <translation>EyeTribe: negalima atkurti %1</translation>
    </message>
    <message>
        <source>EyeTribe: replaying %1 (recorded from %2 at %3)</source>
        <translation>EyeTribe: atkuriamas %1 (įrašyta iš %2, %3)</translation>
    </message>
    <message>
        <source>EyeTribe: connection lost (%1, recorded)</source>
        <translation>EyeTribe: ryšys nutrūko (%1, įraše)</translation>
    </message>
    <message>
        <source>EyeTribe: replay of %1 finished</source>
        <translation>EyeTribe: %1 atkūrimas baigtas</translation>
    </message>
    <message>
        <source>EyeTribe: not calibrated — run the calibration</source>
        <translation>EyeTribe: nekalibruotas — atlikite kalibravimą</translation>
    </message>
    <message>
        <source>EyeTribe: eyes not found — sit 45–75 cm in front of the tracker</source>
        <translation>EyeTribe: akys nerastos — sėdėkite 45–75 cm priešais sekimo įrenginį</translation>
    </message>
    <message>
        <source>the server closed the connection</source>
        <translation>serveris nutraukė ryšį</translation>
    </message>
    <message>
        <source>no answer from %1</source>
        <translation>%1 neatsako</translation>
    </message>
    <message>
        <source>the server refused push mode (%1 %2)</source>
        <translation>serveris atsisakė siuntimo režimo (%1 %2)</translation>
    </message>
    <message>
        <source>no reply from the server for %1 ms</source>
        <translation>serveris neatsako jau %1 ms</translation>
    </message>
    <message>
        <source>tracker connected</source>
        <translation>sekimo įrenginys prijungtas</translation>
    </message>
    <message>
        <source>tracker not connected — check its USB 3 cable</source>
        <translation>sekimo įrenginys neprijungtas — patikrinkite jo USB 3 laidą</translation>
    </message>
    <message>
        <source>tracker firmware not supported</source>
        <translation>sekimo įrenginio programinė aparatinė įranga nepalaikoma</translation>
    </message>
    <message>
        <source>tracker needs a USB 3 port</source>
        <translation>sekimo įrenginiui reikia USB 3 jungties</translation>
    </message>
    <message>
        <source>tracker sends no images — replug it</source>
        <translation>sekimo įrenginys nesiunčia vaizdų — iš naujo jį prijunkite</translation>
    </message>
    <message>
        <source>tracker in unknown state</source>
        <translation>sekimo įrenginio būsena nežinoma</translation>
    </message>
    <message>
        <source>failed — calibrate again</source>
        <translation>nepavyko — kalibruokite iš naujo</translation>
    </message>
    <message>
        <source>poor — try calibrating again</source>
        <translation>prastas — pabandykite kalibruoti iš naujo</translation>
    </message>
    <message>
        <source>too inaccurate — calibrate again</source>
        <translation>per netikslus — kalibruokite iš naujo</translation>
    </message>
</context>
<context>
    <name>quadrobot::GoogleSpeech</name>
    <message>
        <source>no Google Cloud API key: set the apiKey parameter or the %1 environment variable</source>
        <translation>nėra Google Cloud API rakto: nustatykite parametrą apiKey arba aplinkos kintamąjį %1</translation>
    </message>
    <message>
        <source>no answer from %1 within %2 ms</source>
        <translation>%1 neatsakė per %2 ms</translation>
    </message>
    <message>
        <source>cannot reach %1: %2</source>
        <translation>nepavyksta pasiekti %1: %2</translation>
    </message>
    <message>
        <source>Google Speech refused the request: HTTP %1 %2%3</source>
        <translation>Google Speech atmetė užklausą: HTTP %1 %2%3</translation>
    </message>
    <message>
        <source>recognising with %1</source>
        <translation>atpažįstama su %1</translation>
    </message>
    <message>
        <source>sending utterances of %1</source>
        <translation>siunčiami %1 ištarimai</translation>
    </message>
    <message>
        <source>listening on %1</source>
        <translation>klausomasi per %1</translation>
    </message>
    <message>
        <source>endpoint: &quot;%1&quot; is not an http(s) address</source>
        <translation>endpoint: &quot;%1&quot; nėra http(s) adresas</translation>
    </message>
    <message>
        <source>cannot start an HTTP request (out of memory?)</source>
        <translation>negalima pradėti HTTP užklausos (trūksta atminties?)</translation>
    </message>
</context>
<context>
    <name>quadrobot::HandlerManager</name>
    <message>
        <source>skipped: it blocked in the previous run</source>
        <translation>praleistas: praėjusį kartą jis užstrigo</translation>
    </message>
</context>
<context>
    <name>quadrobot::KeySwitch</name>
    <message>
        <source>&quot;%1&quot; is not a key name (examples: Space, Return, Right, F1, A)</source>
        <translation>&quot;%1&quot; nėra klavišo pavadinimas (pavyzdžiai: Space, Return, Right, F1, A)</translation>
    </message>
</context>
<context>
    <name>quadrobot::KeyboardLayout</name>
    <message>
        <source>Space</source>
        <translation>Tarpas</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Trinti</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Valyti</translation>
    </message>
    <message>
        <source>Exit</source>
        <translation>Išeiti</translation>
    </message>
    <message>
        <source>Speak</source>
        <translation>Sakyti</translation>
    </message>
    <message>
        <source>expected the root element &lt;layout&gt;, found &lt;%1&gt;</source>
        <translation>šakninis elementas turi būti &lt;layout&gt;, rastas &lt;%1&gt;</translation>
    </message>
    <message>
        <source>multitap=&quot;%1&quot;: expected true or false</source>
        <translation>multitap=&quot;%1&quot;: turi būti true arba false</translation>
    </message>
    <message>
        <source>multitapTimeout=&quot;%1&quot;: expected milliseconds from %2 to %3</source>
        <translation>multitapTimeout=&quot;%1&quot;: turi būti milisekundės nuo %2 iki %3</translation>
    </message>
    <message>
        <source>&lt;%1&gt; is not known in a layout (expected &lt;row&gt;)</source>
        <translation>&lt;%1&gt; išdėstyme nežinomas (turi būti &lt;row&gt;)</translation>
    </message>
    <message>
        <source>&lt;%1&gt; is not known in a row (expected &lt;key&gt;)</source>
        <translation>&lt;%1&gt; eilutėje nežinomas (turi būti &lt;key&gt;)</translation>
    </message>
    <message>
        <source>a text &lt;key&gt; needs chars=&quot;...&quot;</source>
        <translation>tekstiniam &lt;key&gt; reikia chars=&quot;...&quot;</translation>
    </message>
    <message>
        <source>the layout has no &lt;row&gt; with a &lt;key&gt;</source>
        <translation>išdėstyme nėra &lt;row&gt; su &lt;key&gt;</translation>
    </message>
    <message>
        <source>Enter</source>
        <translation>Įvesti</translation>
    </message>
    <message>
        <source>Backspace</source>
        <translation>Trinti atgal</translation>
    </message>
    <message>
        <source>Tab</source>
        <translation>Tab</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>Del</source>
        <translation>Šalinti</translation>
    </message>
    <message>
        <source>←</source>
        <translation>←</translation>
    </message>
    <message>
        <source>→</source>
        <translation>→</translation>
    </message>
    <message>
        <source>↑</source>
        <translation>↑</translation>
    </message>
    <message>
        <source>↓</source>
        <translation>↓</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Pradžia</translation>
    </message>
    <message>
        <source>End</source>
        <translation>Pabaiga</translation>
    </message>
    <message>
        <source>Page up</source>
        <translation>Psl. aukštyn</translation>
    </message>
    <message>
        <source>Page down</source>
        <translation>Psl. žemyn</translation>
    </message>
    <message>
        <source>Ctrl</source>
        <translation>Ctrl</translation>
    </message>
    <message>
        <source>Alt</source>
        <translation>Alt</translation>
    </message>
    <message>
        <source>Shift</source>
        <translation>Shift</translation>
    </message>
    <message>
        <source>Super</source>
        <translation>Super</translation>
    </message>
    <message>
        <source>Send</source>
        <translation>Siųsti</translation>
    </message>
    <message>
        <source>action=&quot;%1&quot;: expected text, space, delete, clear, exit, speak, key, modifier or send</source>
        <translation>action=&quot;%1&quot;: turi būti text, space, delete, clear, exit, speak, key, modifier arba send</translation>
    </message>
    <message>
        <source>a &lt;key action=&quot;key&quot;&gt; needs key=&quot;...&quot;, an X key name (Return, BackSpace, Tab, Escape, Left, F5...)</source>
        <translation>&lt;key action=&quot;key&quot;&gt; reikia key=&quot;...&quot;, X klavišo pavadinimo (Return, BackSpace, Tab, Escape, Left, F5...)</translation>
    </message>
    <message>
        <source>key=&quot;%1&quot;: a modifier is one of %2</source>
        <translation>key=&quot;%1&quot;: modifikatorius yra vienas iš %2</translation>
    </message>
</context>
<context>
    <name>quadrobot::MindWave</name>
    <message>
        <source>MindWave: no serial port configured (parameter &quot;port&quot;)</source>
        <translation>MindWave: nenurodytas nuoseklusis prievadas (parametras &quot;port&quot;)</translation>
    </message>
    <message>
        <source>MindWave: baud must be 9600, 57600 or 115200</source>
        <translation>MindWave: spartos (baud) reikšmė turi būti 9600, 57600 arba 115200</translation>
    </message>
    <message>
        <source>MindWave headset: no data for %1 s — reconnecting</source>
        <translation>MindWave lankas: %1 s negaunama duomenų — jungiamasi iš naujo</translation>
    </message>
    <message>
        <source>MindWave: cannot open %1 (%2)</source>
        <translation>MindWave: negalima atverti %1 (%2)</translation>
    </message>
    <message>
        <source>MindWave dongle: searching for the headset</source>
        <translation>MindWave USB imtuvas: ieškoma lanko</translation>
    </message>
    <message>
        <source>MindWave: waiting for headset data</source>
        <translation>MindWave: laukiama lanko duomenų</translation>
    </message>
    <message>
        <source>%1 — retrying in %2 s</source>
        <translation>%1 — bandoma vėl po %2 s</translation>
    </message>
    <message>
        <source>MindWave headset: connected</source>
        <translation>MindWave lankas: prijungtas</translation>
    </message>
    <message>
        <source>MindWave: cannot replay %1</source>
        <translation>MindWave: negalima atkurti %1</translation>
    </message>
    <message>
        <source>MindWave: replaying %1 (recorded from %2 at %3)</source>
        <translation>MindWave: atkuriamas %1 (įrašyta iš %2, %3)</translation>
    </message>
    <message>
        <source>MindWave: replay of %1 finished</source>
        <translation>MindWave: %1 atkūrimas baigtas</translation>
    </message>
    <message>
        <source>MindWave headset: connected, signal good</source>
        <translation>MindWave lankas: prijungtas, signalas geras</translation>
    </message>
    <message>
        <source>MindWave headset: no skin contact — adjust the sensor on the forehead and the ear clip</source>
        <translation>MindWave lankas: nėra kontakto su oda — pataisykite jutiklį ant kaktos ir ausies segtuką</translation>
    </message>
    <message>
        <source>MindWave headset: poor signal — keep still</source>
        <translation>MindWave lankas: silpnas signalas — nejudėkite</translation>
    </message>
    <message>
        <source>MindWave dongle: headset %1 connected</source>
        <translation>MindWave USB imtuvas: lankas %1 prijungtas</translation>
    </message>
    <message>
        <source>MindWave dongle: headset not found — switch the headset on</source>
        <translation>MindWave USB imtuvas: lankas nerastas — įjunkite lanką</translation>
    </message>
    <message>
        <source>MindWave dongle: headset disconnected — reconnecting</source>
        <translation>MindWave USB imtuvas: lankas atsijungė — jungiamasi iš naujo</translation>
    </message>
</context>
<context>
    <name>quadrobot::Navigator</name>
    <message>
        <source>there is no previous screen to go back to</source>
        <translation>nėra ankstesnio ekrano, į kurį būtų galima grįžti</translation>
    </message>
    <message>
        <source>there is no screen &quot;%1&quot; (configured: %2)</source>
        <translation>ekrano &quot;%1&quot; nėra (sukonfigūruoti: %2)</translation>
    </message>
</context>
<context>
    <name>quadrobot::ObjectHandler</name>
    <message>
        <source>end of recording</source>
        <translation>įrašo pabaiga</translation>
    </message>
    <message>
        <source>parameter &apos;sourceType&apos;: &apos;%1&apos; is not pcd, stereo or openni2</source>
        <translation>parametras „sourceType“: „%1“ nėra pcd, stereo ar openni2</translation>
    </message>
    <message>
        <source>parameter &apos;source&apos; (a .pcd file or folder) is empty</source>
        <translation>parametras „source“ (.pcd failas arba aplankas) tuščias</translation>
    </message>
    <message>
        <source>parameter &apos;source&apos; (a folder of stereo pairs) is empty and no stereo camera devices are set</source>
        <translation>parametras „source“ (stereoporų aplankas) tuščias, o stereokameros įrenginiai nenurodyti</translation>
    </message>
    <message>
        <source>Projector highlights are off (no calibration file configured); the objects are listed on the screen.</source>
        <translation>Projektoriaus paryškinimai išjungti (nenurodytas kalibravimo failas); daiktai išvardyti ekrane.</translation>
    </message>
    <message>
        <source>Projector not calibrated (%1): the objects are listed on the screen only. Run quadrobot-calibrate to calibrate it.</source>
        <translation>Projektorius nekalibruotas (%1): daiktai išvardyti tik ekrane. Kalibruokite jį su quadrobot-calibrate.</translation>
    </message>
    <message>
        <source>Projector window not opened (%1): the objects are listed on the screen only.</source>
        <translation>Projektoriaus langas neatvertas (%1): daiktai išvardyti tik ekrane.</translation>
    </message>
    <message>
        <source>Projector highlights on %1</source>
        <translation>Projektoriaus paryškinimai: %1</translation>
    </message>
</context>
<context>
    <name>quadrobot::Parameters</name>
    <message>
        <source>parameter without a &quot;name&quot;</source>
        <translation>parametras be &quot;name&quot;</translation>
    </message>
    <message>
        <source>parameter &quot;%1&quot;: unknown type &quot;%2&quot;</source>
        <translation>parametras &quot;%1&quot;: nežinomas tipas &quot;%2&quot;</translation>
    </message>
    <message>
        <source>parameter &quot;%1&quot;: a choice needs &quot;choices&quot;</source>
        <translation>parametras &quot;%1&quot;: pasirinkimui reikia &quot;choices&quot;</translation>
    </message>
    <message>
        <source>parameter &quot;%1&quot;: bad default: %2</source>
        <translation>parametras &quot;%1&quot;: bloga numatytoji reikšmė: %2</translation>
    </message>
    <message>
        <source>%1: %2 is below the minimum %3</source>
        <translation>%1: %2 mažesnis už minimumą %3</translation>
    </message>
    <message>
        <source>%1: %2 is above the maximum %3</source>
        <translation>%1: %2 didesnis už maksimumą %3</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a whole number</source>
        <translation>%1: &quot;%2&quot; nėra sveikasis skaičius</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a number</source>
        <translation>%1: &quot;%2&quot; nėra skaičius</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not true or false</source>
        <translation>%1: &quot;%2&quot; nėra true ar false</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not one of %3</source>
        <translation>%1: &quot;%2&quot; nėra vienas iš %3</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a colour</source>
        <translation>%1: &quot;%2&quot; nėra spalva</translation>
    </message>
    <message>
        <source>parameters[%1]: &quot;%2&quot; is listed twice</source>
        <translation>parameters[%1]: &quot;%2&quot; nurodytas du kartus</translation>
    </message>
    <message>
        <source>unknown parameter &quot;%1&quot;</source>
        <translation>nežinomas parametras &quot;%1&quot;</translation>
    </message>
</context>
<context>
    <name>quadrobot::PluginCatalog</name>
    <message>
        <source>not a Qt plugin or cannot be read (%1)</source>
        <translation>tai ne Qt papildinys arba jo negalima perskaityti (%1)</translation>
    </message>
    <message>
        <source>metadata has no &quot;name&quot;</source>
        <translation>metaduomenyse nėra &quot;name&quot;</translation>
    </message>
    <message>
        <source>metadata &quot;kind&quot; &quot;%1&quot; is not one of controlHandler, fuser, textHandler</source>
        <translation>metaduomenų &quot;kind&quot; &quot;%1&quot; nėra vienas iš controlHandler, fuser, textHandler</translation>
    </message>
    <message>
        <source>no such plugin is installed (looked in %1; available %2: %3)</source>
        <translation>toks papildinys neįdiegtas (ieškota %1; yra %2: %3)</translation>
    </message>
    <message>
        <source>it implements %1, but a %2 (%3) is needed here</source>
        <translation>jis įgyvendina %1, o čia reikia %2 (%3)</translation>
    </message>
    <message>
        <source>cannot load %1: %2</source>
        <translation>negalima įkelti %1: %2</translation>
    </message>
    <message>
        <source>its root object is not a %1 factory</source>
        <translation>jo šakninis objektas nėra %1 gamykla</translation>
    </message>
    <message>
        <source>its factory did not return within %1 ms</source>
        <translation>jo gamykla negrįžo per %1 ms</translation>
    </message>
    <message>
        <source>it failed while starting: %1</source>
        <translation>jis sutriko paleidžiamas: %1</translation>
    </message>
    <message>
        <source>it failed while starting (unknown exception)</source>
        <translation>jis sutriko paleidžiamas (nežinoma išimtis)</translation>
    </message>
    <message>
        <source>the plugin refused to start</source>
        <translation>papildinys atsisakė pasileisti</translation>
    </message>
</context>
<context>
    <name>quadrobot::PluginMetadata</name>
    <message>
        <source>Automatic scanning: emits moveForward at a fixed interval; any selection from any device restarts the interval (thesis 3.5.4).</source>
        <translation>Automatinis skenavimas: tolygiais intervalais siunčia moveForward; bet kurio įrenginio pasirinkimas intervalą pradeda iš naujo (disertacijos 3.5.4 sk.).</translation>
    </message>
    <message>
        <source>Time the highlight stays on each item (scan rate).</source>
        <translation>Kiek laiko paryškinimas lieka ant kiekvieno elemento (skenavimo sparta).</translation>
    </message>
    <message>
        <source>Extra time on the first step after a selection, so the patient can get ready.</source>
        <translation>Papildomas laikas pirmam žingsniui po pasirinkimo, kad pacientas spėtų pasiruošti.</translation>
    </message>
    <message>
        <source>Stop scanning after this many steps without a selection (0: never stop). Any command resumes it.</source>
        <translation>Sustabdyti skenavimą po tiek žingsnių be pasirinkimo (0: nestabdyti niekada). Bet kuri komanda jį atnaujina.</translation>
    </message>
    <message>
        <source>Start scanning right away.</source>
        <translation>Pradėti skenuoti iš karto.</translation>
    </message>
    <message>
        <source>The Eye Tribe eye tracker through its Tracker Server TCP/JSON API (thesis 3.5.3): gaze moves the cursor, a short blink selects.</source>
        <translation>The Eye Tribe akių sekimo įrenginys per jo Tracker Server TCP/JSON API (disertacijos 3.5.3 sk.): žvilgsnis valdo žymeklį, trumpas mirktelėjimas pasirenka.</translation>
    </message>
    <message>
        <source>Computer running EyeTribe Server</source>
        <translation>Kompiuteris, kuriame veikia EyeTribe Server</translation>
    </message>
    <message>
        <source>TCP port of EyeTribe Server (6555 unless changed in its configuration)</source>
        <translation>EyeTribe Server TCP prievadas (6555, jei nepakeistas jo konfigūracijoje)</translation>
    </message>
    <message>
        <source>Extra cursor smoothing: 0 uses the tracker&apos;s points as they are, higher values steady a jumpy gaze but lag more</source>
        <translation>Papildomas žymeklio glodinimas: 0 – sekimo įrenginio taškai naudojami tokie, kokie yra; didesnės reikšmės nuramina šokinėjantį žvilgsnį, bet labiau vėluoja</translation>
    </message>
    <message>
        <source>Select the current item with a blink</source>
        <translation>Pasirinkti dabartinį elementą mirktelėjimu</translation>
    </message>
    <message>
        <source>Shortest eye closure that counts as a blink; raise it (e.g. 300) so only deliberate blinks select</source>
        <translation>Trumpiausias akių užmerkimas, laikomas mirktelėjimu; padidinkite (pvz., iki 300), kad pasirinktų tik tyčiniai mirktelėjimai</translation>
    </message>
    <message>
        <source>Longest eye closure that counts as a blink; longer ones are looking away or resting</source>
        <translation>Ilgiausias akių užmerkimas, laikomas mirktelėjimu; ilgesni reiškia nusisukimą ar poilsį</translation>
    </message>
    <message>
        <source>Time without gaze before the user is told the tracker cannot see their eyes</source>
        <translation>Laikas be žvilgsnio, po kurio naudotojui pranešama, kad sekimo įrenginys nemato jo akių</translation>
    </message>
    <message>
        <source>Record the raw Tracker Server messages next to the session log, for replay (docs/report.md)</source>
        <translation>Įrašyti neapdorotus Tracker Server pranešimus šalia seanso žurnalo, kad juos būtų galima atkurti (docs/report.md)</translation>
    </message>
    <message>
        <source>Largest recording file; recording stops there, the device keeps working</source>
        <translation>Didžiausias įrašo failas; pasiekus jį įrašymas sustoja, įrenginys veikia toliau</translation>
    </message>
    <message>
        <source>Replay this device recording (devices-*.jsonl) through the decoders instead of opening the device</source>
        <translation>Atkurti šį įrenginio įrašą (devices-*.jsonl) per dekoderius, užuot atvėrus įrenginį</translation>
    </message>
    <message>
        <source>original: each chunk at its recorded time; fast: as fast as possible, on the recorded clock</source>
        <translation>original: kiekviena dalis įrašytu laiku; fast: kuo greičiau, pagal įrašo laikrodį</translation>
    </message>
    <message>
        <source>Speech keywords recognised by Google Cloud Speech-to-Text (speech:recognize v1): short utterances from the microphone are sent to the cloud and their words mapped to commands (thesis 3.5.6). Needs an API key and network.</source>
        <translation>Raktiniai žodžiai, atpažįstami Google Cloud Speech-to-Text (speech:recognize v1): trumpi ištarimai iš mikrofono siunčiami į debesį, o jų žodžiai paverčiami komandomis (disertacijos 3.5.6 sk.). Reikia API rakto ir tinklo.</translation>
    </message>
    <message>
        <source>Google Cloud API key with Speech-to-Text enabled; empty: read GOOGLE_SPEECH_API_KEY from the environment.</source>
        <translation>Google Cloud API raktas su įjungta Speech-to-Text paslauga; tuščia – skaitomas aplinkos kintamasis GOOGLE_SPEECH_API_KEY.</translation>
    </message>
    <message>
        <source>BCP-47 language of the speech, e.g. en-US or lt-LT.</source>
        <translation>Kalbos BCP-47 kodas, pvz., en-US arba lt-LT.</translation>
    </message>
    <message>
        <source>Ignore transcripts the service is less sure of than this (0..1).</source>
        <translation>Nepaisyti nuorašų, kuriais paslauga tikresnė mažiau nei tiek (0..1).</translation>
    </message>
    <message>
        <source>Give up on a request after this long and report the service unavailable.</source>
        <translation>Po tiek laiko atsisakyti užklausos ir pranešti, kad paslauga nepasiekiama.</translation>
    </message>
    <message>
        <source>Service address (tests point it at a local server).</source>
        <translation>Paslaugos adresas (testuose nukreipiamas į vietinį serverį).</translation>
    </message>
    <message>
        <source>Silence that ends an utterance.</source>
        <translation>Tyla, kuri užbaigia ištarimą.</translation>
    </message>
    <message>
        <source>Send the utterances of this WAV or 16 kHz raw file instead of the microphone.</source>
        <translation>Siųsti šio WAV arba 16 kHz raw failo ištarimus, o ne mikrofono.</translation>
    </message>
    <message>
        <source>With audioFile: play it at the pace of real time.</source>
        <translation>Su audioFile: leisti jį tikruoju laiku.</translation>
    </message>
    <message>
        <source>Microphone to use (part of its name); empty for the system default.</source>
        <translation>Naudojamas mikrofonas (pavadinimo dalis); tuščia – sistemos numatytasis.</translation>
    </message>
    <message>
        <source>Keyboard keys and mouse buttons as switches. Most commercial switch interfaces present themselves as a key or a mouse button.</source>
        <translation>Klaviatūros klavišai ir pelės mygtukai kaip jungikliai. Dauguma parduodamų jungiklių sąsajų kompiuteriui atrodo kaip klavišas arba pelės mygtukas.</translation>
    </message>
    <message>
        <source>Keys that move to the next item (comma-separated Qt key names).</source>
        <translation>Klavišai, pereinantys prie kito elemento (kableliais atskirti Qt klavišų pavadinimai).</translation>
    </message>
    <message>
        <source>Keys that move to the previous item.</source>
        <translation>Klavišai, grįžtantys prie ankstesnio elemento.</translation>
    </message>
    <message>
        <source>Keys that select the current item.</source>
        <translation>Klavišai, pasirenkantys dabartinį elementą.</translation>
    </message>
    <message>
        <source>Mouse button that moves to the next item.</source>
        <translation>Pelės mygtukas, pereinantis prie kito elemento.</translation>
    </message>
    <message>
        <source>Mouse button that selects the current item.</source>
        <translation>Pelės mygtukas, pasirenkantis dabartinį elementą.</translation>
    </message>
    <message>
        <source>A second press of the same switch sooner than this is ignored (tremor, bouncing contacts).</source>
        <translation>Antras to paties jungiklio paspaudimas greičiau nei per tiek laiko nepaisomas (drebulys, virpantys kontaktai).</translation>
    </message>
    <message>
        <source>NeuroSky MindWave EEG headset over its ThinkGear serial stream (thesis 3.5.2): attention selects the current item, meditation moves forward.</source>
        <translation>NeuroSky MindWave EEG lankas per jo ThinkGear nuoseklųjį srautą (disertacijos 3.5.2 sk.): dėmesys pasirenka dabartinį elementą, meditacija pereina toliau.</translation>
    </message>
    <message>
        <source>Serial port of the headset: the USB dongle (/dev/ttyUSB0), a Bluetooth link (/dev/rfcomm0) or a TGAM adapter</source>
        <translation>Lanko nuoseklusis prievadas: USB imtuvas (/dev/ttyUSB0), Bluetooth ryšys (/dev/rfcomm0) arba TGAM adapteris</translation>
    </message>
    <message>
        <source>115200 for the MindWave USB dongle, 57600 (or 9600) for TGAM and Bluetooth headsets</source>
        <translation>115200 MindWave USB imtuvui, 57600 (arba 9600) TGAM ir Bluetooth lankams</translation>
    </message>
    <message>
        <source>Talk to the MindWave USB dongle (auto-connect, status replies); auto means on at 115200 bit/s</source>
        <translation>Bendrauti su MindWave USB imtuvu (automatinis prisijungimas, būsenos atsakymai); auto reiškia įjungta esant 115200 bit/s</translation>
    </message>
    <message>
        <source>Attention level (0-100) at which the current item is selected</source>
        <translation>Dėmesio lygis (0–100), kuriam esant pasirenkamas dabartinis elementas</translation>
    </message>
    <message>
        <source>Meditation level (0-100) at which the next item becomes current</source>
        <translation>Meditacijos lygis (0–100), kuriam esant dabartiniu tampa kitas elementas</translation>
    </message>
    <message>
        <source>How far (in level points) a level must drop below its threshold before it can trigger again</source>
        <translation>Kiek (lygio taškais) lygis turi nukristi žemiau slenksčio, kad vėl galėtų suveikti</translation>
    </message>
    <message>
        <source>Time after any command during which no other command is issued</source>
        <translation>Laikas po bet kurios komandos, per kurį kita komanda neišduodama</translation>
    </message>
    <message>
        <source>Silence after which the headset counts as lost and the port is reopened</source>
        <translation>Tyla, po kurios lankas laikomas atsijungusiu ir prievadas atveriamas iš naujo</translation>
    </message>
    <message>
        <source>Record the raw ThinkGear byte stream next to the session log, for replay (docs/report.md)</source>
        <translation>Įrašyti neapdorotą ThinkGear baitų srautą šalia seanso žurnalo, kad jį būtų galima atkurti (docs/report.md)</translation>
    </message>
    <message>
        <source>Forwards every command of every device to the screen (thesis 3.5.7).</source>
        <translation>Perduoda kiekvieno įrenginio kiekvieną komandą ekranui (disertacijos 3.5.7 sk.).</translation>
    </message>
    <message>
        <source>Tabletop objects from an RGB-D source (thesis 3.5.9, 4.1.2): table plane, Euclidean clusters, cylinder/sphere fits or boxes, stable ids; exposes the object list model to the ObjectSelector screen and publishes the selected object.</source>
        <translation>Daiktai ant stalo iš RGB-D šaltinio (disertacijos 3.5.9, 4.1.2 sk.): stalo plokštuma, Euklido sankaupos, cilindrų ar sferų aproksimacijos arba dėžės, pastovūs id; daiktų sąrašą teikia ObjectSelector ekranui ir paskelbia pasirinktą daiktą.</translation>
    </message>
    <message>
        <source>Where the 3-D pictures come from: recorded .pcd clouds, the stereo camera (Cyclops matching; set planeDistance and minHeight to about 0.03 m, stereo depth is coarser), or a Kinect / Xtion (OpenNI2).</source>
        <translation>Iš kur gaunami 3D vaizdai: įrašyti .pcd debesys, stereokamera (Cyclops atitikimas; planeDistance ir minHeight nustatykite apie 0,03 m, stereogylis šiurkštesnis) arba Kinect / Xtion (OpenNI2).</translation>
    </message>
    <message>
        <source>pcd: a .pcd file (replayed as a still camera) or a folder of .pcd frames (a recorded sequence). stereo: a Middlebury scene folder (im0.png, im1.png, calib.txt), a folder of scenes, or a folder of left*/right* images; empty to use the stereo camera devices.</source>
        <translation>pcd: .pcd failas (atkuriamas kaip nejudanti kamera) arba .pcd kadrų aplankas (įrašyta seka). stereo: Middlebury scenos aplankas (im0.png, im1.png, calib.txt), scenų aplankas arba left*/right* vaizdų aplankas; tuščia – naudoti stereokameros įrenginius.</translation>
    </message>
    <message>
        <source>stereo: calibration of the stereo camera (calib.txt or a .yml with M1 D1 M2 D2 R T). Empty: the one in the source folder.</source>
        <translation>stereo: stereokameros kalibravimas (calib.txt arba .yml su M1 D1 M2 D2 R T). Tuščia – esantis šaltinio aplanke.</translation>
    </message>
    <message>
        <source>stereo camera, left sensor (e.g. /dev/video0); used when &apos;source&apos; is empty.</source>
        <translation>stereokamera, kairysis jutiklis (pvz., /dev/video0); naudojamas, kai „source“ tuščias.</translation>
    </message>
    <message>
        <source>stereo camera, right sensor (e.g. /dev/video1).</source>
        <translation>stereokamera, dešinysis jutiklis (pvz., /dev/video1).</translation>
    </message>
    <message>
        <source>stereo: disparity search range; 0 = the recording&apos;s own (calib.txt ndisp) or 64.</source>
        <translation>stereo: nesutapimo (disparity) paieškos sritis; 0 – paties įrašo (calib.txt ndisp) arba 64.</translation>
    </message>
    <message>
        <source>stereo: points farther than this are dropped (stereo depth there is noise).</source>
        <translation>stereo: toliau esantys taškai atmetami (ten stereogylis yra triukšmas).</translation>
    </message>
    <message>
        <source>stereo: Cyclops options over the tuned configuration, key=value:key=value (docs/stereo.md).</source>
        <translation>stereo: Cyclops parinktys, nustelbiančios suderintą konfigūraciją, raktas=reikšmė:raktas=reikšmė (docs/stereo.md).</translation>
    </message>
    <message>
        <source>openni2: device URI, #2 for the second camera, or an .oni recording. Empty: the first camera.</source>
        <translation>openni2: įrenginio URI, #2 – antroji kamera, arba .oni įrašas. Tuščia – pirmoji kamera.</translation>
    </message>
    <message>
        <source>Replay a recorded sequence forever.</source>
        <translation>Atkurti įrašytą seką be pabaigos.</translation>
    </message>
    <message>
        <source>Pause between processed frames (100 ms: 10 frames per second).</source>
        <translation>Pauzė tarp apdorojamų kadrų (100 ms: 10 kadrų per sekundę).</translation>
    </message>
    <message>
        <source>Folder of object models (.pcd or .obj, metres) for classification; empty: shapes only.</source>
        <translation>Daiktų modelių aplankas (.pcd arba .obj, metrais) klasifikavimui; tuščia – tik formos.</translation>
    </message>
    <message>
        <source>Neighbouring camera points closer than this (at 1 m; grows with distance squared) belong to one object.</source>
        <translation>Gretimi kameros taškai, esantys arčiau nei tiek (1 m atstumu; auga kaip atstumo kvadratas), priklauso vienam daiktui.</translation>
    </message>
    <message>
        <source>Smallest object in camera points (300 is about a 4 cm object at 1 m).</source>
        <translation>Mažiausias daiktas kameros taškais (300 – maždaug 4 cm daiktas 1 m atstumu).</translation>
    </message>
    <message>
        <source>Points lower than this above the table are table, not object.</source>
        <translation>Taškai, esantys žemiau nei tiek virš stalo, laikomi stalu, o ne daiktu.</translation>
    </message>
    <message>
        <source>Points this close to the table plane belong to the table.</source>
        <translation>Taškai, tiek arti stalo plokštumos, priklauso stalui.</translation>
    </message>
    <message>
        <source>Camera-projector calibration file (quadrobot-calibrate --out). Empty or missing: no projector highlights, the list works on the screen.</source>
        <translation>Kameros ir projektoriaus kalibravimo failas (quadrobot-calibrate --out). Tuščia arba failo nėra – projektorius nieko neparyškina, sąrašas veikia ekrane.</translation>
    </message>
    <message>
        <source>Monitor the projector is connected to (0 = primary display).</source>
        <translation>Monitorius, prie kurio prijungtas projektorius (0 – pagrindinis ekranas).</translation>
    </message>
    <message>
        <source>Pulse the current object&apos;s highlight (the study&apos;s users asked for animation).</source>
        <translation>Pulsuojantis dabartinio daikto paryškinimas (tyrimo dalyviai prašė animacijos).</translation>
    </message>
    <message>
        <source>Mesh list (e.g. config/models/meshes.txt): recognised objects are highlighted with their CAD mesh instead of their box.</source>
        <translation>Tinklelių sąrašas (pvz., config/models/meshes.txt): atpažinti daiktai paryškinami jų CAD tinkleliu, o ne dėže.</translation>
    </message>
    <message>
        <source>Speech keywords from the microphone (or an audio file) with the PocketSphinx en-us model; each keyword gives one command the moment it is spoken (thesis 3.5.5).</source>
        <translation>Raktiniai žodžiai iš mikrofono (arba garso failo) su PocketSphinx en-us modeliu; kiekvienas raktinis žodis vos ištartas duoda vieną komandą (disertacijos 3.5.5 sk.).</translation>
    </message>
    <message>
        <source>Words missing from the dictionary with their phones, e.g. &apos;labas=L AA B AH S; taip=T AY P&apos;.</source>
        <translation>Žodyne trūkstami žodžiai su jų fonemomis, pvz., &apos;labas=L AA B AH S; taip=T AY P&apos;.</translation>
    </message>
    <message>
        <source>Decode this WAV or 16 kHz raw file instead of listening to the microphone (checking recordings).</source>
        <translation>Atpažinti šį WAV arba 16 kHz raw failą, užuot klausiusis mikrofono (įrašams tikrinti).</translation>
    </message>
    <message>
        <source>With audioFile: play it at the pace of real time (off: as fast as possible).</source>
        <translation>Su audioFile: leisti jį tikruoju laiku (išjungta – kuo greičiau).</translation>
    </message>
    <message>
        <source>With keyphrase: how long the recogniser waits after a keyword for a better match before firing.</source>
        <translation>Su keyphrase: kiek atpažintuvas po raktinio žodžio laukia geresnio atitikmens prieš suveikdamas.</translation>
    </message>
    <message>
        <source>A keyword counts only after this much silence, so words inside a conversation give no command, not even after a comma (&quot;Yes, okay.&quot;). 0: off.</source>
        <translation>Raktinis žodis įskaitomas tik po tiek tylos, kad pokalbio žodžiai neduotų komandų, net po kablelio („Yes, okay.“). 0: išjungta.</translation>
    </message>
    <message>
        <source>verify: each short utterance said after a pause is checked against the keywords and a free phone loop (any speaker, few false commands; fires once you pause). enrolled: the same utterances compared with this user&apos;s own recordings of each keyword (quadrobot-speech-train --enrol; most accurate). keyphrase: PocketSphinx keyword search, fires sooner but also on conversation.</source>
        <translation>verify: kiekvienas trumpas po pauzės ištartas žodis tikrinamas pagal raktinius žodžius ir laisvą fonemų ciklą (bet kuris kalbėtojas, mažai klaidingų komandų; suveikia, kai padarote pauzę). enrolled: tie patys ištarimai lyginami su paties naudotojo kiekvieno raktinio žodžio įrašais (quadrobot-speech-train --enrol; tiksliausias). keyphrase: PocketSphinx raktinių žodžių paieška, suveikia greičiau, bet ir per pokalbį.</translation>
    </message>
    <message>
        <source>With enrolled: this user&apos;s keyword templates (JSON written by quadrobot-speech-train --enrol). If it is missing or damaged, the speaker-independent verify method is used and the device status says why.</source>
        <translation>Su enrolled: šio naudotojo raktinių žodžių šablonai (JSON, kurį rašo quadrobot-speech-train --enrol). Jei failo nėra arba jis sugadintas, naudojamas nuo kalbėtojo nepriklausomas metodas verify, o įrenginio būsena nurodo priežastį.</translation>
    </message>
    <message>
        <source>With enrolled: largest distance to the user&apos;s recordings per keyword (e.g. next=4.1, ok=3.8; others 2.0); quadrobot-speech-train --enrol picks them from the user&apos;s other speech.</source>
        <translation>Su enrolled: didžiausias atstumas iki naudotojo įrašų kiekvienam raktiniam žodžiui (pvz., next=4.1, ok=3.8; kitiems 2.0); quadrobot-speech-train --enrol juos parenka pagal kitą naudotojo kalbą.</translation>
    </message>
    <message>
        <source>With enrolled: the other keywords must be at least this much farther away than the one heard.</source>
        <translation>Su enrolled: kiti raktiniai žodžiai turi būti bent tiek toliau nei išgirstasis.</translation>
    </message>
    <message>
        <source>With verify: the pause after a command that ends it; shorter fires sooner, too short splits a word at its stop consonant.</source>
        <translation>Su verify: pauzė po komandos, kuri ją užbaigia; trumpesnė suveikia greičiau, per trumpa perskelia žodį ties sprogstamuoju priebalsiu.</translation>
    </message>
    <message>
        <source>With enrolled: a keyword fires only after this much silence after it, and not at all if more speech follows sooner (a command is said on its own, with a pause after it as before it). Costs this minus endSilence in latency; at most endSilence: fire as soon as the utterance ends.</source>
        <translation>Su enrolled: raktinis žodis suveikia tik po tiek tylos po jo, o jei kalba tęsiasi anksčiau – visai nesuveikia (komanda tariama atskirai, su pauze po jos, kaip ir prieš ją). Vėlinimas – ši reikšmė minus endSilence; ne daugiau kaip endSilence – suveikti vos pasibaigus ištarimui.</translation>
    </message>
    <message>
        <source>With verify: speech longer than this without a pause is a sentence, never a command.</source>
        <translation>Su verify: ilgesnė kalba be pauzės yra sakinys, niekada ne komanda.</translation>
    </message>
    <message>
        <source>With verify: the phone loop: none (default, any phone after any phone, measured best) or a phonetic language model (empty: the installed en-us-phone.lm.bin).</source>
        <translation>Su verify: fonemų ciklas: none (numatytasis, bet kuri fonema po bet kurios, matuojant geriausias) arba fonetinis kalbos modelis (tuščia – įdiegtas en-us-phone.lm.bin).</translation>
    </message>
    <message>
        <source>PocketSphinx acoustic model folder; empty for the installed en-us model.</source>
        <translation>PocketSphinx akustinio modelio aplankas; tuščia – įdiegtas en-us modelis.</translation>
    </message>
    <message>
        <source>Pronunciation dictionary; empty for the installed cmudict-en-us.</source>
        <translation>Tarimo žodynas; tuščia – įdiegtas cmudict-en-us.</translation>
    </message>
    <message>
        <source>A virtual device that plays a timed script of commands (demos, end-to-end tests, replaying a task).</source>
        <translation>Virtualus įrenginys, grojantis komandų scenarijų laiku (demonstracijos, galutiniai testai, užduoties atkūrimas).</translation>
    </message>
    <message>
        <source>Script file: one step per line, &apos;DELAY_MS COMMAND [X Y]&apos;, DELAY after the previous step; # starts a comment.</source>
        <translation>Scenarijaus failas: po vieną žingsnį eilutėje, &apos;DELAY_MS COMMAND [X Y]&apos;, DELAY po ankstesnio žingsnio; # pradeda komentarą.</translation>
    </message>
    <message>
        <source>The script inline instead of a file; steps separated by &apos;;&apos;.</source>
        <translation>Scenarijus tiesiogiai, be failo; žingsniai atskiriami &apos;;&apos;.</translation>
    </message>
    <message>
        <source>Wait before the first step.</source>
        <translation>Laukti prieš pirmą žingsnį.</translation>
    </message>
    <message>
        <source>Start again after the last step.</source>
        <translation>Po paskutinio žingsnio pradėti iš naujo.</translation>
    </message>
    <message>
        <source>Replay the commands of a recorded session (an events-*.jsonl file) with their original timing.</source>
        <translation>Atkurti įrašyto seanso (events-*.jsonl failo) komandas jų pradiniu laiku.</translation>
    </message>
    <message>
        <source>Only replay the commands of this device instance (empty: every device).</source>
        <translation>Atkurti tik šio įrenginio egzemplioriaus komandas (tuščia – visų įrenginių).</translation>
    </message>
    <message>
        <source>Sip/Puff switch presenting itself as a USB HID mouse, e.g. Origin Instruments Sip/Puff Breeze (thesis 3.5.1): counts sips and puffs and maps them to commands.</source>
        <translation>Įkvėpimo ir iškvėpimo (Sip/Puff) jungiklis, kompiuteriui atrodantis kaip USB HID pelė, pvz., Origin Instruments Sip/Puff Breeze (disertacijos 3.5.1 sk.): skaičiuoja įkvėpimus ir iškvėpimus ir paverčia juos komandomis.</translation>
    </message>
    <message>
        <source>USB vendor id of the switch, hex (0x1234) or decimal; the log lists the HID devices found</source>
        <translation>Jungiklio USB gamintojo id, šešioliktainis (0x1234) arba dešimtainis; rasti HID įrenginiai išvardijami žurnale</translation>
    </message>
    <message>
        <source>USB product id of the switch, hex (0x5678) or decimal</source>
        <translation>Jungiklio USB gaminio id, šešioliktainis (0x5678) arba dešimtainis</translation>
    </message>
    <message>
        <source>HID usage page to pick one interface of a composite device (0x1 = generic desktop); empty for any</source>
        <translation>HID naudojimo puslapis (usage page) vienai sudėtinio įrenginio sąsajai pasirinkti (0x1 – generic desktop); tuščia – bet kuri</translation>
    </message>
    <message>
        <source>Serial number, to tell two identical switches apart; empty for any</source>
        <translation>Serijos numeris dviem vienodiems jungikliams atskirti; tuščia – bet kuris</translation>
    </message>
    <message>
        <source>Device path (/dev/hidraw3); overrides the ids when set</source>
        <translation>Įrenginio kelias (/dev/hidraw3); nurodytas nustelbia id</translation>
    </message>
    <message>
        <source>Byte of the input report holding the button bits (1 if the device sends a report id first)</source>
        <translation>Įvesties ataskaitos baitas su mygtukų bitais (1, jei įrenginys pirmiausia siunčia ataskaitos id)</translation>
    </message>
    <message>
        <source>Mouse button the device sends for a sip; the puff is the other one</source>
        <translation>Pelės mygtukas, kurį įrenginys siunčia įkvėpus; iškvėpimas – kitas</translation>
    </message>
    <message>
        <source>Count-to-command table: sipN or puffN = moveForward, moveBackward or selectCurrent</source>
        <translation>Skaičiaus ir komandos lentelė: sipN arba puffN = moveForward, moveBackward arba selectCurrent</translation>
    </message>
    <message>
        <source>Shortest sip or puff that counts; shorter ones are ignored</source>
        <translation>Trumpiausias įskaitomas įkvėpimas ar iškvėpimas; trumpesnių nepaisoma</translation>
    </message>
    <message>
        <source>A puff starting this soon after a sip (or a sip after a puff) is ignored as a rebound</source>
        <translation>Iškvėpimas, prasidėjęs tiek greitai po įkvėpimo (arba įkvėpimas po iškvėpimo), nepaisomas kaip atatranka</translation>
    </message>
    <message>
        <source>Pause that ends a series of sips or puffs and issues its command</source>
        <translation>Pauzė, kuri užbaigia įkvėpimų ar iškvėpimų seriją ir išduoda jos komandą</translation>
    </message>
    <message>
        <source>Record the raw HID input reports next to the session log, for replay (docs/report.md)</source>
        <translation>Įrašyti neapdorotas HID įvesties ataskaitas šalia seanso žurnalo, kad jas būtų galima atkurti (docs/report.md)</translation>
    </message>
    <message>
        <source>Word prediction for the TextInput screen with specialized topic models, a general English model and online learning (thesis 3.5.10, 4.4).</source>
        <translation>Žodžių spėjimas TextInput ekranui su specializuotais temų modeliais, bendruoju anglų kalbos modeliu ir mokymusi darbo metu (disertacijos 3.5.10, 4.4 sk.).</translation>
    </message>
    <message>
        <source>quadrobot: specialized + general model with learning (best); presage: plain Presage on the topic model (thesis baseline)</source>
        <translation>quadrobot: specializuotas ir bendrasis modelis su mokymusi (geriausia); presage: paprastas Presage su temos modeliu (disertacijos atskaitos taškas)</translation>
    </message>
    <message>
        <source>Folder with the topic models; empty uses the shipped ones</source>
        <translation>Temų modelių aplankas; tuščia – naudojami pateikiami kartu</translation>
    </message>
    <message>
        <source>General English model (ARPA or Sphinx .lm.bin) so that words outside the topic can still be completed; empty or unreadable uses standardModel</source>
        <translation>Bendrasis anglų kalbos modelis (ARPA arba Sphinx .lm.bin), kad būtų galima užbaigti ir ne temos žodžius; tuščia arba neperskaitomas – naudojamas standardModel</translation>
    </message>
    <message>
        <source>Presage&apos;s standard English model, the general model when generalModel is not available</source>
        <translation>Standartinis Presage anglų kalbos modelis – bendrasis modelis, kai generalModel nėra</translation>
    </message>
    <message>
        <source>Word list for words no model knows; empty for none</source>
        <translation>Žodžių sąrašas žodžiams, kurių nežino joks modelis; tuščia – be jo</translation>
    </message>
    <message>
        <source>How many words the prediction row offers</source>
        <translation>Kiek žodžių siūlo spėjimų eilutė</translation>
    </message>
    <message>
        <source>N-gram order: how many words (minus one) of context are used</source>
        <translation>N-gramų eilė: kiek konteksto žodžių (minus vienas) naudojama</translation>
    </message>
    <message>
        <source>Remember what the patient types, in their own store (never the shipped model)</source>
        <translation>Įsiminti, ką renka pacientas, jo paties saugykloje (niekada ne pateiktame modelyje)</translation>
    </message>
    <message>
        <source>Folder of the patient&apos;s learning store; empty uses the user data folder</source>
        <translation>Paciento mokymosi saugyklos aplankas; tuščia – naudotojo duomenų aplankas</translation>
    </message>
    <message>
        <source>Any switch the operating system sees (USB switch interface, foot pedal, joystick-type switch box, a spare keyboard), read system-wide through evdev, so it works while another application has the focus.</source>
        <translation>Bet kuris operacinės sistemos matomas jungiklis (USB jungiklių sąsaja, kojinis pedalas, vairalazdės tipo jungiklių dėžutė, atsarginė klaviatūra), skaitomas visoje sistemoje per evdev, todėl veikia ir tada, kai aktyvi kita programa.</translation>
    </message>
    <message>
        <source>The device: its name as the system lists it, vvvv:pppp USB ids, or a path (/dev/input/by-id/... stays the same across replugs)</source>
        <translation>Įrenginys: jo pavadinimas, kaip jį rodo sistema, USB id vvvv:pppp arba kelias (/dev/input/by-id/... nesikeičia iš naujo prijungus)</translation>
    </message>
    <message>
        <source>Keys, buttons or axis directions that select (evdev names: KEY_SPACE, BTN_0, BTN_SOUTH, ABS_X+)</source>
        <translation>Klavišai, mygtukai arba ašių kryptys, kurie pasirenka (evdev pavadinimai: KEY_SPACE, BTN_0, BTN_SOUTH, ABS_X+)</translation>
    </message>
    <message>
        <source>Keys, buttons or axis directions that move to the next item</source>
        <translation>Klavišai, mygtukai arba ašių kryptys, kurie pereina prie kito elemento</translation>
    </message>
    <message>
        <source>Keys, buttons or axis directions that move to the previous item</source>
        <translation>Klavišai, mygtukai arba ašių kryptys, kurie grįžta prie ankstesnio elemento</translation>
    </message>
    <message>
        <source>A press this soon after the same switch&apos;s last press or release is a bounce and ignored</source>
        <translation>Paspaudimas taip greitai po to paties jungiklio paskutinio paspaudimo ar atleidimo yra atšokimas ir nepaisomas</translation>
    </message>
    <message>
        <source>A press counts once held this long (a shorter touch is ignored: tremor); 0 counts at once</source>
        <translation>Paspaudimas įskaitomas, kai laikoma tiek laiko (trumpesnis prisilietimas nepaisomas: drebulys); 0 – įskaitoma iš karto</translation>
    </message>
    <message>
        <source>Take the device for Quadrobot alone: its presses do not also type into other applications</source>
        <translation>Įrenginį naudoja tik Quadrobot: jo paspaudimai nerašo į kitas programas</translation>
    </message>
    <message>
        <source>Play an evemu-record recording (evemu-tools) through the switch logic instead of opening the device</source>
        <translation>Leisti evemu-record įrašą (evemu-tools) per jungiklio logiką, užuot atvėrus įrenginį</translation>
    </message>
    <message>
        <source>original: each event at its recorded time; fast: as fast as possible, on the recorded clock</source>
        <translation>original: kiekvienas įvykis įrašytu laiku; fast: kuo greičiau, pagal įrašo laikrodį</translation>
    </message>
    <message>
        <source>Language of prediction: English or Lithuanian models and word forms (the interface language unless set here)</source>
        <translation>Spėjimo kalba: anglų arba lietuvių kalbos modeliai ir žodžių formos (jei čia nenustatyta – sąsajos kalba)</translation>
    </message>
    <message>
        <source>Topic model to predict with: the file &lt;topic&gt;.db in the model folder (lt/&lt;topic&gt;.db for Lithuanian); a keyboard screen&apos;s own topic property replaces it while shown</source>
        <translation>Temos modelis spėjimui: failas &lt;tema&gt;.db modelių aplanke (lietuvių kalbai – lt/&lt;tema&gt;.db); kol rodomas klaviatūros ekranas, jį pakeičia to ekrano topic savybė</translation>
    </message>
    <message>
        <source>Interpolation weights, e.g. topic=0.6 everyday=0.1 general=0.2 onboard=0.05 recent=0.05 learned=0.2; empty uses the language&apos;s defaults</source>
        <translation>Interpoliacijos svoriai, pvz., topic=0.6 everyday=0.1 general=0.2 onboard=0.05 recent=0.05 learned=0.2; tuščia – naudojami kalbos numatytieji</translation>
    </message>
    <message>
        <source>Onboard&apos;s English word counts (Debian onboard-data), a general source when its weight is above 0</source>
        <translation>Onboard anglų kalbos žodžių dažniai (Debian onboard-data) – bendrasis šaltinis, kai jo svoris didesnis už 0</translation>
    </message>
    <message>
        <source>The words the patient says and the command each gives (the same table as PocketSphinx: keyword=command pairs, comma separated).</source>
        <translation>Žodžiai, kuriuos taria pacientas, ir kiekvieno jų komanda (ta pati lentelė kaip PocketSphinx: raktinis_žodis=komanda poros, atskirtos kableliais).</translation>
    </message>
    <message>
        <source>The words the patient says (any language) and the command each gives; in the configuration keyword=command pairs, comma separated (commands: moveForward, moveBackward, selectCurrent).</source>
        <translation>Žodžiai, kuriuos taria pacientas (bet kuria kalba), ir kiekvieno jų komanda; konfigūracijoje raktinis_žodis=komanda poros, atskirtos kableliais (komandos: moveForward, moveBackward, selectCurrent).</translation>
    </message>
    <message>
        <source>With keyphrase: detection threshold per keyword as a power of ten, e.g. next=-40 (-20 = 1e-20); lower hears more but errs more. Keywords not named get -20 (next -40, ok -10, as measured).</source>
        <translation>Su keyphrase: kiekvieno raktinio žodžio aptikimo slenkstis kaip dešimties laipsnis, pvz., next=-40 (-20 = 1e-20); mažesnis išgirsta daugiau, bet daugiau ir klysta. Nenurodyti raktiniai žodžiai gauna -20 (next -40, ok -10, kaip išmatuota).</translation>
    </message>
    <message>
        <source>With verify: minimum confidence per keyword, e.g. next=-2.72 (log-likelihood ratio per 10 ms frame against a free phone loop, -10..10); higher is stricter. Keywords not named get -1 (next -2.72, ok 1.36, as measured); quadrobot-speech-train picks them.</source>
        <translation>Su verify: mažiausias kiekvieno raktinio žodžio patikimumas, pvz., next=-2.72 (logaritminis tikėtinumų santykis 10 ms kadrui, palyginti su laisvu fonemų ciklu, -10..10); didesnis – griežtesnis. Nenurodyti raktiniai žodžiai gauna -1 (next -2.72, ok 1.36, kaip išmatuota); juos parenka quadrobot-speech-train.</translation>
    </message>
    <message>
        <source>Camera device (V4L2): /dev/video0, or its number (0)</source>
        <translation>Kamera (V4L2): /dev/video0 arba jos numeris (0)</translation>
    </message>
    <message>
        <source>Picture width asked of the camera</source>
        <translation>Vaizdo plotis, kurio prašoma iš kameros</translation>
    </message>
    <message>
        <source>Picture height asked of the camera</source>
        <translation>Vaizdo aukštis, kurio prašoma iš kameros</translation>
    </message>
    <message>
        <source>Frames per second asked of the camera</source>
        <translation>Kadrų per sekundę, kurių prašoma iš kameros</translation>
    </message>
    <message>
        <source>Read this video file instead of the camera (demos, tests, re-running a recorded session); paced by replayTiming</source>
        <translation>Skaityti šį vaizdo įrašo failą vietoj kameros (demonstracijos, testai, įrašyto seanso pakartojimas); tempą nustato replayTiming</translation>
    </message>
    <message>
        <source>The camera picture is a mirror image (selfie view): swaps left and right for winks, turns and the pointer</source>
        <translation>Kameros vaizdas yra veidrodinis (asmenukės vaizdas): sukeičia kairę ir dešinę mirktelėjimams, pasukimams ir žymekliui</translation>
    </message>
    <message>
        <source>Face detector (YuNet ONNX); empty: the shipped models/face/yunet_2022mar.onnx</source>
        <translation>Veido aptikiklis (YuNet ONNX); tuščia – pateikiamas models/face/yunet_2022mar.onnx</translation>
    </message>
    <message>
        <source>dlib 68-point landmark model (Debian package libdlib-data)</source>
        <translation>dlib 68 taškų orientyrų modelis (Debian paketas libdlib-data)</translation>
    </message>
    <message>
        <source>Run the face detector on every Nth frame and follow the face in between (1: every frame; higher saves processor time)</source>
        <translation>Veido aptikiklį leisti kas N-tame kadre, o tarp jų veidą sekti (1 – kiekviename kadre; didesnė reikšmė taupo procesoriaus laiką)</translation>
    </message>
    <message>
        <source>Longer side of the picture the face detector sees; raise it for a face far from the camera</source>
        <translation>Ilgesnioji vaizdo, kurį mato veido aptikiklis, kraštinė; padidinkite, jei veidas toli nuo kameros</translation>
    </message>
    <message>
        <source>Detector confidence a face needs (0-1); raise it if posters or screens are taken for faces</source>
        <translation>Pasikliovimas, kurio reikia veidui (0–1); padidinkite, jei plakatai ar ekranai palaikomi veidais</translation>
    </message>
    <message>
        <source>Move the pointer with the head (select with dwell on the screens, or with a gesture)</source>
        <translation>Žymeklį valdyti galva (ekranuose pasirenkama užlaikymu arba gestu)</translation>
    </message>
    <message>
        <source>Head movement that takes the pointer across the whole screen, in eye distances (nose travel); smaller is faster</source>
        <translation>Galvos judesys, kuriuo žymeklis pereina visą ekrano plotį, atstumais tarp akių (nosies poslinkis); mažesnis – greičiau</translation>
    </message>
    <message>
        <source>Head movement that takes the pointer from top to bottom, in eye distances; smaller is faster</source>
        <translation>Galvos judesys, kuriuo žymeklis pereina nuo viršaus iki apačios, atstumais tarp akių; mažesnis – greičiau</translation>
    </message>
    <message>
        <source>Pointer steadiness at rest: the One Euro filter&apos;s lowest cut-off; lower is steadier but lags more</source>
        <translation>Žymeklio stabilumas ramybėje: žemiausias One Euro filtro ribinis dažnis; mažesnis – stabiliau, bet labiau vėluoja</translation>
    </message>
    <message>
        <source>How quickly the smoothing lets a fast head movement through (One Euro beta); higher lags less when moving</source>
        <translation>Kaip greitai glodinimas praleidžia greitą galvos judesį (One Euro beta); didesnė – mažiau vėluoja judant</translation>
    </message>
    <message>
        <source>Only head movement faster than this lets the smoothing through, so that a still head&apos;s tremble does not; lower follows slow movements sooner</source>
        <translation>Glodinimą praleidžia tik už šią ribą greitesnis galvos judesys, kad ramiai laikomos galvos virpėjimas jo nepraleistų; mažesnė – greičiau seka lėtus judesius</translation>
    </message>
    <message>
        <source>The pointer stays put until the head asks for a move larger than this</source>
        <translation>Žymeklis nejuda, kol galva neprašo didesnio poslinkio nei šis</translation>
    </message>
    <message>
        <source>What moves the pointer: nose (where the nose is in the picture: turning and leaning both move it) or pose (which way the head faces, from the 3-D head pose: only turning and nodding move it)</source>
        <translation>Kas judina žymeklį: nose (kur paveikslėlyje yra nosis: jį judina ir galvos pasukimas, ir pasilenkimas) arba pose (kur atsukta galva, pagal trimatę galvos padėtį: jį judina tik galvos pasukimas ir linktelėjimas)</translation>
    </message>
    <message>
        <source>A face whose eyes are closer together than this in the picture (far from the camera, or a low-resolution camera) gets a larger dead zone, so the pointer does not shake; 0: the same for every face</source>
        <translation>Veidui, kurio akys paveikslėlyje arčiau viena kitos nei ši riba (toli nuo kameros arba mažos raiškos kamera), nejautros zona didinama, kad žymeklis nedrebėtų; 0 – visiems veidams vienoda</translation>
    </message>
    <message>
        <source>Close both eyes (see eyes): the command it gives (off: not used; recentre: the head&apos;s position now becomes the screen centre; pausePointer: stops or restarts the pointer)</source>
        <translation>Užmerkti abi akis (žr. eyes): komanda, kurią duoda šis gestas (off – nenaudojamas; recentre – dabartinė galvos padėtis tampa ekrano centru; pausePointer – sustabdo arba vėl paleidžia žymeklį)</translation>
    </message>
    <message>
        <source>Close both eyes (see eyes): the gesture counts from this value on (fraction of the open eye lost (0 open, about 0.5 closed)); lower is more sensitive</source>
        <translation>Užmerkti abi akis (žr. eyes): gestas įskaitomas nuo šios reikšmės (kokia atmerktos akies dalis prarasta: 0 – atmerkta, apie 0,5 – užmerkta); mažesnė reikšmė – jautriau</translation>
    </message>
    <message>
        <source>Close both eyes (see eyes): the gesture ends only this far below the threshold, so a held gesture that wavers gives one command</source>
        <translation>Užmerkti abi akis (žr. eyes): gestas baigiasi tik nukritus tiek žemiau slenksčio, todėl laikomas ir svyruojantis gestas duoda vieną komandą</translation>
    </message>
    <message>
        <source>Close both eyes (see eyes): hold this long before the command (longer than a natural blink or a syllable)</source>
        <translation>Užmerkti abi akis (žr. eyes): tiek laiko išlaikyti iki komandos (ilgiau nei natūralus mirktelėjimas ar skiemuo)</translation>
    </message>
    <message>
        <source>Close both eyes (see eyes): no second command of this gesture sooner than this after the last one</source>
        <translation>Užmerkti abi akis (žr. eyes): antroji šio gesto komanda – ne anksčiau nei praėjus tiek laiko po ankstesnės</translation>
    </message>
    <message>
        <source>Close both eyes, or either eye (for someone who can close only one)</source>
        <translation>Užmerkti abi akis arba bet kurią vieną (tam, kas gali užmerkti tik vieną)</translation>
    </message>
    <message>
        <source>Close the left eye only: the command it gives (off: not used; recentre: the head&apos;s position now becomes the screen centre; pausePointer: stops or restarts the pointer)</source>
        <translation>Užmerkti tik kairę akį: komanda, kurią duoda šis gestas (off – nenaudojamas; recentre – dabartinė galvos padėtis tampa ekrano centru; pausePointer – sustabdo arba vėl paleidžia žymeklį)</translation>
    </message>
    <message>
        <source>Close the left eye only: the gesture counts from this value on (how much more the left eye is closed than the right); lower is more sensitive</source>
        <translation>Užmerkti tik kairę akį: gestas įskaitomas nuo šios reikšmės (kiek kairė akis labiau užmerkta nei dešinė); mažesnė reikšmė – jautriau</translation>
    </message>
    <message>
        <source>Close the left eye only: the gesture ends only this far below the threshold, so a held gesture that wavers gives one command</source>
        <translation>Užmerkti tik kairę akį: gestas baigiasi tik nukritus tiek žemiau slenksčio, todėl laikomas ir svyruojantis gestas duoda vieną komandą</translation>
    </message>
    <message>
        <source>Close the left eye only: hold this long before the command (longer than a natural blink or a syllable)</source>
        <translation>Užmerkti tik kairę akį: tiek laiko išlaikyti iki komandos (ilgiau nei natūralus mirktelėjimas ar skiemuo)</translation>
    </message>
    <message>
        <source>Close the left eye only: no second command of this gesture sooner than this after the last one</source>
        <translation>Užmerkti tik kairę akį: antroji šio gesto komanda – ne anksčiau nei praėjus tiek laiko po ankstesnės</translation>
    </message>
    <message>
        <source>Close the right eye only: the command it gives (off: not used; recentre: the head&apos;s position now becomes the screen centre; pausePointer: stops or restarts the pointer)</source>
        <translation>Užmerkti tik dešinę akį: komanda, kurią duoda šis gestas (off – nenaudojamas; recentre – dabartinė galvos padėtis tampa ekrano centru; pausePointer – sustabdo arba vėl paleidžia žymeklį)</translation>
    </message>
    <message>
        <source>Close the right eye only: the gesture counts from this value on (how much more the right eye is closed than the left); lower is more sensitive</source>
        <translation>Užmerkti tik dešinę akį: gestas įskaitomas nuo šios reikšmės (kiek dešinė akis labiau užmerkta nei kairė); mažesnė reikšmė – jautriau</translation>
    </message>
    <message>
        <source>Close the right eye only: the gesture ends only this far below the threshold, so a held gesture that wavers gives one command</source>
        <translation>Užmerkti tik dešinę akį: gestas baigiasi tik nukritus tiek žemiau slenksčio, todėl laikomas ir svyruojantis gestas duoda vieną komandą</translation>
    </message>
    <message>
        <source>Close the right eye only: hold this long before the command (longer than a natural blink or a syllable)</source>
        <translation>Užmerkti tik dešinę akį: tiek laiko išlaikyti iki komandos (ilgiau nei natūralus mirktelėjimas ar skiemuo)</translation>
    </message>
    <message>
        <source>Close the right eye only: no second command of this gesture sooner than this after the last one</source>
        <translation>Užmerkti tik dešinę akį: antroji šio gesto komanda – ne anksčiau nei praėjus tiek laiko po ankstesnės</translation>
    </message>
    <message>
        <source>Open the mouth wide: the command it gives (off: not used; recentre: the head&apos;s position now becomes the screen centre; pausePointer: stops or restarts the pointer)</source>
        <translation>Plačiai išsižioti: komanda, kurią duoda šis gestas (off – nenaudojamas; recentre – dabartinė galvos padėtis tampa ekrano centru; pausePointer – sustabdo arba vėl paleidžia žymeklį)</translation>
    </message>
    <message>
        <source>Open the mouth wide: the gesture counts from this value on (lip gap in eye distances); lower is more sensitive</source>
        <translation>Plačiai išsižioti: gestas įskaitomas nuo šios reikšmės (tarpas tarp lūpų, matuojant atstumais tarp akių); mažesnė reikšmė – jautriau</translation>
    </message>
    <message>
        <source>Open the mouth wide: the gesture ends only this far below the threshold, so a held gesture that wavers gives one command</source>
        <translation>Plačiai išsižioti: gestas baigiasi tik nukritus tiek žemiau slenksčio, todėl laikomas ir svyruojantis gestas duoda vieną komandą</translation>
    </message>
    <message>
        <source>Open the mouth wide: hold this long before the command (longer than a natural blink or a syllable)</source>
        <translation>Plačiai išsižioti: tiek laiko išlaikyti iki komandos (ilgiau nei natūralus mirktelėjimas ar skiemuo)</translation>
    </message>
    <message>
        <source>Open the mouth wide: no second command of this gesture sooner than this after the last one</source>
        <translation>Plačiai išsižioti: antroji šio gesto komanda – ne anksčiau nei praėjus tiek laiko po ankstesnės</translation>
    </message>
    <message>
        <source>Raise the eyebrows: the command it gives (off: not used; recentre: the head&apos;s position now becomes the screen centre; pausePointer: stops or restarts the pointer)</source>
        <translation>Pakelti antakius: komanda, kurią duoda šis gestas (off – nenaudojamas; recentre – dabartinė galvos padėtis tampa ekrano centru; pausePointer – sustabdo arba vėl paleidžia žymeklį)</translation>
    </message>
    <message>
        <source>Raise the eyebrows: the gesture counts from this value on (rise of the brows relative to their rest); lower is more sensitive</source>
        <translation>Pakelti antakius: gestas įskaitomas nuo šios reikšmės (antakių pakilimas, palyginti su ramybės padėtimi); mažesnė reikšmė – jautriau</translation>
    </message>
    <message>
        <source>Raise the eyebrows: the gesture ends only this far below the threshold, so a held gesture that wavers gives one command</source>
        <translation>Pakelti antakius: gestas baigiasi tik nukritus tiek žemiau slenksčio, todėl laikomas ir svyruojantis gestas duoda vieną komandą</translation>
    </message>
    <message>
        <source>Raise the eyebrows: hold this long before the command (longer than a natural blink or a syllable)</source>
        <translation>Pakelti antakius: tiek laiko išlaikyti iki komandos (ilgiau nei natūralus mirktelėjimas ar skiemuo)</translation>
    </message>
    <message>
        <source>Raise the eyebrows: no second command of this gesture sooner than this after the last one</source>
        <translation>Pakelti antakius: antroji šio gesto komanda – ne anksčiau nei praėjus tiek laiko po ankstesnės</translation>
    </message>
    <message>
        <source>Turn the head to the left: the command it gives (off: not used; recentre: the head&apos;s position now becomes the screen centre; pausePointer: stops or restarts the pointer)</source>
        <translation>Pasukti galvą į kairę: komanda, kurią duoda šis gestas (off – nenaudojamas; recentre – dabartinė galvos padėtis tampa ekrano centru; pausePointer – sustabdo arba vėl paleidžia žymeklį)</translation>
    </message>
    <message>
        <source>Turn the head to the left: the gesture counts from this value on (degrees from the neutral head); lower is more sensitive</source>
        <translation>Pasukti galvą į kairę: gestas įskaitomas nuo šios reikšmės (laipsniai nuo neutralios galvos padėties); mažesnė reikšmė – jautriau</translation>
    </message>
    <message>
        <source>Turn the head to the left: the gesture ends only this far below the threshold, so a held gesture that wavers gives one command</source>
        <translation>Pasukti galvą į kairę: gestas baigiasi tik nukritus tiek žemiau slenksčio, todėl laikomas ir svyruojantis gestas duoda vieną komandą</translation>
    </message>
    <message>
        <source>Turn the head to the left: hold this long before the command (longer than a natural blink or a syllable)</source>
        <translation>Pasukti galvą į kairę: tiek laiko išlaikyti iki komandos (ilgiau nei natūralus mirktelėjimas ar skiemuo)</translation>
    </message>
    <message>
        <source>Turn the head to the left: no second command of this gesture sooner than this after the last one</source>
        <translation>Pasukti galvą į kairę: antroji šio gesto komanda – ne anksčiau nei praėjus tiek laiko po ankstesnės</translation>
    </message>
    <message>
        <source>Turn the head to the right: the command it gives (off: not used; recentre: the head&apos;s position now becomes the screen centre; pausePointer: stops or restarts the pointer)</source>
        <translation>Pasukti galvą į dešinę: komanda, kurią duoda šis gestas (off – nenaudojamas; recentre – dabartinė galvos padėtis tampa ekrano centru; pausePointer – sustabdo arba vėl paleidžia žymeklį)</translation>
    </message>
    <message>
        <source>Turn the head to the right: the gesture counts from this value on (degrees from the neutral head); lower is more sensitive</source>
        <translation>Pasukti galvą į dešinę: gestas įskaitomas nuo šios reikšmės (laipsniai nuo neutralios galvos padėties); mažesnė reikšmė – jautriau</translation>
    </message>
    <message>
        <source>Turn the head to the right: the gesture ends only this far below the threshold, so a held gesture that wavers gives one command</source>
        <translation>Pasukti galvą į dešinę: gestas baigiasi tik nukritus tiek žemiau slenksčio, todėl laikomas ir svyruojantis gestas duoda vieną komandą</translation>
    </message>
    <message>
        <source>Turn the head to the right: hold this long before the command (longer than a natural blink or a syllable)</source>
        <translation>Pasukti galvą į dešinę: tiek laiko išlaikyti iki komandos (ilgiau nei natūralus mirktelėjimas ar skiemuo)</translation>
    </message>
    <message>
        <source>Turn the head to the right: no second command of this gesture sooner than this after the last one</source>
        <translation>Pasukti galvą į dešinę: antroji šio gesto komanda – ne anksčiau nei praėjus tiek laiko po ankstesnės</translation>
    </message>
    <message>
        <source>Tip the head down: the command it gives (off: not used; recentre: the head&apos;s position now becomes the screen centre; pausePointer: stops or restarts the pointer)</source>
        <translation>Palenkti galvą žemyn: komanda, kurią duoda šis gestas (off – nenaudojamas; recentre – dabartinė galvos padėtis tampa ekrano centru; pausePointer – sustabdo arba vėl paleidžia žymeklį)</translation>
    </message>
    <message>
        <source>Tip the head down: the gesture counts from this value on (degrees from the neutral head); lower is more sensitive</source>
        <translation>Palenkti galvą žemyn: gestas įskaitomas nuo šios reikšmės (laipsniai nuo neutralios galvos padėties); mažesnė reikšmė – jautriau</translation>
    </message>
    <message>
        <source>Tip the head down: the gesture ends only this far below the threshold, so a held gesture that wavers gives one command</source>
        <translation>Palenkti galvą žemyn: gestas baigiasi tik nukritus tiek žemiau slenksčio, todėl laikomas ir svyruojantis gestas duoda vieną komandą</translation>
    </message>
    <message>
        <source>Tip the head down: hold this long before the command (longer than a natural blink or a syllable)</source>
        <translation>Palenkti galvą žemyn: tiek laiko išlaikyti iki komandos (ilgiau nei natūralus mirktelėjimas ar skiemuo)</translation>
    </message>
    <message>
        <source>Tip the head down: no second command of this gesture sooner than this after the last one</source>
        <translation>Palenkti galvą žemyn: antroji šio gesto komanda – ne anksčiau nei praėjus tiek laiko po ankstesnės</translation>
    </message>
    <message>
        <source>No command from any gesture sooner than this after the previous one (a yawn gives one command, not two)</source>
        <translation>Jokio gesto komanda ne anksčiau nei praėjus tiek laiko po ankstesnės (žiovulys duoda vieną komandą, ne dvi)</translation>
    </message>
    <message>
        <source>No commands while the head is turned further than this from its neutral (the face cannot be measured well)</source>
        <translation>Jokių komandų, kol galva pasukta nuo neutralios padėties daugiau nei tiek (veido gerai išmatuoti negalima)</translation>
    </message>
    <message>
        <source>No commands while the face is darker than this grey level (0-255)</source>
        <translation>Jokių komandų, kol veidas tamsesnis už šį pilkumo lygį (0–255)</translation>
    </message>
    <message>
        <source>No commands while a second face at least this large (area, relative to the patient&apos;s) is in the picture; smaller faces in the background are ignored</source>
        <translation>Jokių komandų, kol vaizde yra antras bent tokio dydžio veidas (plotas, palyginti su paciento); mažesni veidai fone nepaisomi</translation>
    </message>
    <message>
        <source>Without a usable face for this long the device counts as lost and auto-scan takes over (0: never)</source>
        <translation>Tiek laiko nesant tinkamo veido įrenginys laikomas prarastu ir įsijungia automatinis skenavimas (0 – niekada)</translation>
    </message>
    <message>
        <source>Record the measured frames (face landmarks, not the pictures) next to the session log, for replay (docs/report.md)</source>
        <translation>Įrašyti išmatuotus kadrus (veido orientyrus, ne vaizdus) šalia seanso žurnalo, kad būtų galima pakartoti (docs/report.md)</translation>
    </message>
    <message>
        <source>Largest recording file (about 30 KB per second of camera); recording stops there, the device keeps working</source>
        <translation>Didžiausias įrašo failas (apie 30 KB per kameros sekundę); pasiekus jį įrašymas sustoja, įrenginys veikia toliau</translation>
    </message>
    <message>
        <source>Replay this recording (devices-*.jsonl) through the gesture logic instead of opening the camera</source>
        <translation>Pakartoti šį įrašą (devices-*.jsonl) per gestų logiką, užuot atvėrus kamerą</translation>
    </message>
    <message>
        <source>original: frames at their recorded rate; fast: as fast as possible, on the recorded clock (also for video)</source>
        <translation>original: kadrai įrašytu dažniu; fast: kuo greičiau, pagal įrašo laikrodį (tinka ir vaizdo įrašui)</translation>
    </message>
    <message>
        <source>A webcam as an input device: the head moves the pointer, facial gestures (closed eyes, winks, open mouth, raised brows, head turns, nod) give commands. YuNet face detection (OpenCV) and dlib&apos;s 68 landmarks, on a worker thread.</source>
        <translation>Internetinė kamera kaip įvesties įrenginys: galva valdo žymeklį, veido gestai (užmerktos akys, mirktelėjimai viena akimi, praverta burna, pakelti antakiai, galvos pasukimai, linktelėjimas) duoda komandas. YuNet veido aptikimas (OpenCV) ir dlib 68 orientyrai, atskirame darbo sraute.</translation>
    </message>
</context>
<context>
    <name>quadrobot::PocketSphinx</name>
    <message>
        <source>method enrolled needs the user&apos;s keyword templates (parameter &quot;templates&quot;, written by quadrobot-speech-train)</source>
        <translation>metodui enrolled reikia naudotojo raktinių žodžių šablonų (parametras &quot;templates&quot;, juos rašo quadrobot-speech-train)</translation>
    </message>
    <message>
        <source>%1: no enrolment recordings of the keyword &quot;%2&quot; (record it with quadrobot-speech-train)</source>
        <translation>%1: nėra raktinio žodžio &quot;%2&quot; įrašų (įrašykite jį su quadrobot-speech-train)</translation>
    </message>
    <message>
        <source>%1: not a PocketSphinx acoustic model (no mdef; install pocketsphinx-en-us)</source>
        <translation>%1: tai ne PocketSphinx akustinis modelis (nėra mdef; įdiekite pocketsphinx-en-us)</translation>
    </message>
    <message>
        <source>%1: no such pronunciation dictionary</source>
        <translation>%1: tokio tarimo žodyno nėra</translation>
    </message>
    <message>
        <source>PocketSphinx refused its configuration</source>
        <translation>PocketSphinx atmetė savo konfigūraciją</translation>
    </message>
    <message>
        <source>%1: PocketSphinx could not load this model</source>
        <translation>%1: PocketSphinx nepavyko įkelti šio modelio</translation>
    </message>
    <message>
        <source>cannot write the keyword list: %1</source>
        <translation>negalima įrašyti raktinių žodžių sąrašo: %1</translation>
    </message>
    <message>
        <source>keyword &quot;%1&quot;: &quot;%2&quot; is not in the dictionary; give its phones in &quot;pronunciations&quot; (e.g. %2=N EH K S T)</source>
        <translation>raktinis žodis &quot;%1&quot;: &quot;%2&quot; žodyne nėra; nurodykite jo fonemas parametre &quot;pronunciations&quot; (pvz., %2=N EH K S T)</translation>
    </message>
    <message>
        <source>PocketSphinx refused the keyword list</source>
        <translation>PocketSphinx atmetė raktinių žodžių sąrašą</translation>
    </message>
    <message>
        <source>sphinxbase refused the MFCC front-end configuration</source>
        <translation>sphinxbase atmetė MFCC apdorojimo konfigūraciją</translation>
    </message>
    <message>
        <source>sphinxbase could not create its MFCC front end</source>
        <translation>sphinxbase nepavyko sukurti MFCC apdorojimo</translation>
    </message>
    <message>
        <source>%1: cannot read the enrolment templates: %2</source>
        <translation>%1: negalima perskaityti šablonų: %2</translation>
    </message>
    <message>
        <source>%1: offset %2: not JSON (%3)</source>
        <translation>%1: poslinkis %2: ne JSON (%3)</translation>
    </message>
    <message>
        <source>%1: not an enrolment template file of version %2..%3 with %4 feature values per frame (write it with quadrobot-speech-train)</source>
        <translation>%1: tai ne %2..%3 versijos šablonų failas su %4 požymių reikšmėmis kadrui (sukurkite jį su quadrobot-speech-train)</translation>
    </message>
    <message>
        <source>%1: keywords[%2]: needs a &quot;phrase&quot; and at least one template</source>
        <translation>%1: keywords[%2]: reikia &quot;phrase&quot; ir bent vieno šablono</translation>
    </message>
    <message>
        <source>%1: keywords[%2] (&quot;%3&quot;) template %4 frame %5 value %6 is not a number</source>
        <translation>%1: keywords[%2] (&quot;%3&quot;) šablono %4 kadro %5 reikšmė %6 nėra skaičius</translation>
    </message>
    <message>
        <source>%1: keywords[%2] (&quot;%3&quot;) template %4 has no frames</source>
        <translation>%1: keywords[%2] (&quot;%3&quot;) šablonas %4 neturi kadrų</translation>
    </message>
    <message>
        <source>%1: keywords[%2] (&quot;%3&quot;) template %4: coreFrames must be 1..%5</source>
        <translation>%1: keywords[%2] (&quot;%3&quot;) šablonas %4: coreFrames turi būti 1..%5</translation>
    </message>
    <message>
        <source>%1: keywords[%2] (&quot;%3&quot;) template %4: its audio is %5</source>
        <translation>%1: keywords[%2] (&quot;%3&quot;) šablonas %4: jo garsas %5</translation>
    </message>
    <message>
        <source>longer than %1 s</source>
        <translation>ilgesnis nei %1 s</translation>
    </message>
    <message>
        <source>not base64</source>
        <translation>ne base64</translation>
    </message>
    <message>
        <source>%1: keywords[%2] (&quot;%3&quot;) template %4: its audio (%5 bytes) does not hold frames %6..%7</source>
        <translation>%1: keywords[%2] (&quot;%3&quot;) šablonas %4: jo garse (%5 baitai) nėra kadrų %6..%7</translation>
    </message>
    <message>
        <source>%1: no keyword templates</source>
        <translation>%1: nėra raktinių žodžių šablonų</translation>
    </message>
    <message>
        <source>%1: cannot write the enrolment templates: %2</source>
        <translation>%1: negalima įrašyti šablonų: %2</translation>
    </message>
    <message>
        <source>pronunciations: &quot;%1&quot;: &quot;%2&quot; are not phones of this model</source>
        <translation>pronunciations: &quot;%1&quot;: &quot;%2&quot; nėra šio modelio fonemos</translation>
    </message>
    <message>
        <source>%1: no such phonetic language model (install pocketsphinx-en-us)</source>
        <translation>%1: tokio fonetinio kalbos modelio nėra (įdiekite pocketsphinx-en-us)</translation>
    </message>
    <message>
        <source>PocketSphinx refused the keyword grammar &quot;%1&quot;</source>
        <translation>PocketSphinx atmetė raktinių žodžių gramatiką &quot;%1&quot;</translation>
    </message>
    <message>
        <source>%1: PocketSphinx could not load this phonetic language model</source>
        <translation>%1: PocketSphinx nepavyko įkelti šio fonetinio kalbos modelio</translation>
    </message>
    <message>
        <source>listening on %1%2</source>
        <translation>klausomasi per %1%2</translation>
    </message>
    <message>
        <source>pronunciations: &quot;%1&quot; is not WORD=PHONES (e.g. labas=L AA B AH S)</source>
        <translation>pronunciations: &quot;%1&quot; nėra ŽODIS=FONEMOS (pvz., labas=L AA B AH S)</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not KEYWORD=NUMBER%3</source>
        <translation>%1: &quot;%2&quot; nėra RAKTINIS_ŽODIS=SKAIČIUS%3</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot;: the value must be in %3..%4</source>
        <translation>%1: &quot;%2&quot;: reikšmė turi būti intervale %3..%4</translation>
    </message>
    <message>
        <source>method: &quot;%1&quot; is not verify, enrolled or keyphrase</source>
        <translation>method: &quot;%1&quot; nėra verify, enrolled ar keyphrase</translation>
    </message>
</context>
<context>
    <name>quadrobot::Screen</name>
    <message>
        <source>%1: %2 &quot;%3&quot; needs list=&quot;...&quot;</source>
        <translation>%1: %2 &quot;%3&quot; reikia list=&quot;...&quot;</translation>
    </message>
    <message>
        <source>%1: screen &quot;%2&quot; has the unknown type &quot;%3&quot; (known: %4)</source>
        <translation>%1: ekrano &quot;%2&quot; tipas &quot;%3&quot; nežinomas (žinomi: %4)</translation>
    </message>
</context>
<context>
    <name>quadrobot::ScriptedInput</name>
    <message>
        <source>step %1: &quot;%2&quot; is not a delay in milliseconds</source>
        <translation>žingsnis %1: &quot;%2&quot; nėra delsa milisekundėmis</translation>
    </message>
    <message>
        <source>step %1: expected a command (moveForward, moveBackward, selectCurrent, cursorCoordinates) after the delay</source>
        <translation>žingsnis %1: po delsos turi būti komanda (moveForward, moveBackward, selectCurrent, cursorCoordinates)</translation>
    </message>
    <message>
        <source>step %1: cursorCoordinates needs X Y in pixels</source>
        <translation>žingsnis %1: cursorCoordinates reikia X Y pikseliais</translation>
    </message>
    <message>
        <source>the recording has no commands</source>
        <translation>įraše nėra komandų</translation>
    </message>
    <message>
        <source>the recording has no commands of device &quot;%1&quot;</source>
        <translation>įraše nėra įrenginio &quot;%1&quot; komandų</translation>
    </message>
    <message>
        <source>cannot read the script %1: %2</source>
        <translation>negalima perskaityti scenarijaus %1: %2</translation>
    </message>
    <message>
        <source>cannot read the recording %1: %2</source>
        <translation>negalima perskaityti įrašo %1: %2</translation>
    </message>
    <message>
        <source>the script has no steps (set &quot;script&quot; or &quot;commands&quot;)</source>
        <translation>scenarijuje nėra žingsnių (nustatykite &quot;script&quot; arba &quot;commands&quot;)</translation>
    </message>
</context>
<context>
    <name>quadrobot::SessionLog</name>
    <message>
        <source>cannot create the log folder %1; logging to the console only</source>
        <translation>negalima sukurti žurnalo aplanko %1; žurnalas rašomas tik į konsolę</translation>
    </message>
    <message>
        <source>cannot write the session log %1 (%2); logging to the console only</source>
        <translation>negalima rašyti seanso žurnalo %1 (%2); žurnalas rašomas tik į konsolę</translation>
    </message>
</context>
<context>
    <name>quadrobot::SipPuff</name>
    <message>
        <source>cannot open %1 (permissions? see docs/devices.md for the udev rule)</source>
        <translation>negalima atverti %1 (teisės? udev taisyklė aprašyta docs/devices.md)</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a 16-bit id (0x04d8 or 1240)</source>
        <translation>%1: &quot;%2&quot; nėra 16 bitų id (0x04d8 arba 1240)</translation>
    </message>
    <message>
        <source>Sip/Puff: device %1 not found — plug it in (candidates are listed in the log); retrying in %2 s</source>
        <translation>Sip/Puff: įrenginys %1 nerastas — prijunkite jį (galimi įrenginiai išvardyti žurnale); bandoma vėl po %2 s</translation>
    </message>
    <message>
        <source>Sip/Puff: cannot open %1 (%2); retrying in %3 s</source>
        <translation>Sip/Puff: negalima atverti %1 (%2); bandoma vėl po %3 s</translation>
    </message>
    <message>
        <source>Sip/Puff: device unplugged — reconnecting in %1 s</source>
        <translation>Sip/Puff: įrenginys atjungtas — jungiamasi vėl po %1 s</translation>
    </message>
    <message>
        <source>Sip/Puff: looking for %1</source>
        <translation>Sip/Puff: ieškoma %1</translation>
    </message>
    <message>
        <source>Sip/Puff: cannot replay %1</source>
        <translation>Sip/Puff: negalima atkurti %1</translation>
    </message>
    <message>
        <source>Sip/Puff: replaying %1 (recorded from %2)</source>
        <translation>Sip/Puff: atkuriamas %1 (įrašyta iš %2)</translation>
    </message>
    <message>
        <source>Sip/Puff: replay of %1 finished</source>
        <translation>Sip/Puff: %1 atkūrimas baigtas</translation>
    </message>
    <message>
        <source>commands: &quot;%1&quot; is not like sip1=moveForward</source>
        <translation>commands: &quot;%1&quot; neatitinka pavyzdžio sip1=moveForward</translation>
    </message>
    <message>
        <source>commands: &quot;%1&quot;: count must be 1 to 9</source>
        <translation>commands: &quot;%1&quot;: skaičius turi būti nuo 1 iki 9</translation>
    </message>
    <message>
        <source>commands: &quot;%1&quot; is not a command (moveForward, moveBackward, selectCurrent)</source>
        <translation>commands: &quot;%1&quot; nėra komanda (moveForward, moveBackward, selectCurrent)</translation>
    </message>
    <message>
        <source>commands: no entry (e.g. sip1=moveForward,puff1=selectCurrent)</source>
        <translation>commands: nėra nė vieno įrašo (pvz., sip1=moveForward,puff1=selectCurrent)</translation>
    </message>
</context>
<context>
    <name>quadrobot::TextHandler</name>
    <message>
        <source>model file %1 does not exist</source>
        <translation>modelio failo %1 nėra</translation>
    </message>
    <message>
        <source>cannot write the Presage configuration %1</source>
        <translation>negalima įrašyti Presage konfigūracijos %1</translation>
    </message>
    <message>
        <source>Presage refused %1: %2</source>
        <translation>Presage atmetė %1: %2</translation>
    </message>
    <message>
        <source>Presage failed on %1: %2</source>
        <translation>Presage sutriko su %1: %2</translation>
    </message>
    <message>
        <source>engine: &quot;%1&quot; is not quadrobot or presage</source>
        <translation>engine: &quot;%1&quot; nėra quadrobot ar presage</translation>
    </message>
</context>
<context>
    <name>quadrobot::TextInput</name>
    <message>
        <source>Word prediction is not configured</source>
        <translation>Žodžių spėjimas nesukonfigūruotas</translation>
    </message>
    <message>
        <source>Word prediction is off: %1</source>
        <translation>Žodžių spėjimas išjungtas: %1</translation>
    </message>
    <message>
        <source>%1: %2 &quot;%3&quot; needs layout=&quot;...&quot; (e.g. layouts/qwerty.xml)</source>
        <translation>%1: %2 „%3“ reikia layout=&quot;...&quot; (pvz., layouts/qwerty.xml)</translation>
    </message>
    <message>
        <source>%1: action=&quot;%2&quot; acts on another application: use this layout on an OsKeyboard screen, not TextInput &quot;%3&quot;</source>
        <translation>%1: action=&quot;%2&quot; veikia kitą programą: naudokite šį išdėstymą OsKeyboard ekrane, ne TextInput „%3“</translation>
    </message>
</context>
<context>
    <name>quadrobot::UserConfig</name>
    <message>
        <source>no configuration: neither %1 nor the shipped defaults %2 exist</source>
        <translation>konfigūracijos nėra: nėra nei %1, nei pateikiamų numatytųjų %2</translation>
    </message>
    <message>
        <source>could not make your own copy of the configuration (%1); using the read-only defaults %2</source>
        <translation>nepavyko sukurti jūsų konfigūracijos kopijos (%1); naudojami tik skaitomi numatytieji %2</translation>
    </message>
    <message>
        <source>no home folder</source>
        <translation>nėra namų aplanko</translation>
    </message>
    <message numerus="yes">
        <source>first run: copied the default configuration (%n file(s)) from %1 to %2; quadrobot-settings edits it there</source>
        <translation>
            <numerusform>pirmas paleidimas: numatytoji konfigūracija (%n failas) nukopijuota iš %1 į %2; ją redaguoja quadrobot-settings</numerusform>
            <numerusform>pirmas paleidimas: numatytoji konfigūracija (%n failai) nukopijuota iš %1 į %2; ją redaguoja quadrobot-settings</numerusform>
            <numerusform>pirmas paleidimas: numatytoji konfigūracija (%n failų) nukopijuota iš %1 į %2; ją redaguoja quadrobot-settings</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>quadrobot::XmlDocument</name>
    <message>
        <source>XML syntax error: %1</source>
        <translation>XML sintaksės klaida: %1</translation>
    </message>
    <message>
        <source>the file has no XML element</source>
        <translation>faile nėra XML elemento</translation>
    </message>
    <message>
        <source>cannot read the file: %1</source>
        <translation>negalima perskaityti failo: %1</translation>
    </message>
    <message>
        <source>cannot keep a backup of %1 as %2</source>
        <translation>negalima išsaugoti %1 atsarginės kopijos kaip %2</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>negalima rašyti %1: %2</translation>
    </message>
</context>
<context>
    <name>quadrobot::YesNoScreen</name>
    <message>
        <source>Yes</source>
        <translation>Taip</translation>
    </message>
    <message>
        <source>No</source>
        <translation>Ne</translation>
    </message>
</context>
<context>
    <name>quadrobot::actions::Action</name>
    <message>
        <source>&lt;action type=&quot;%1&quot;&gt; needs %2=&quot;...&quot;</source>
        <translation>&lt;action type=&quot;%1&quot;&gt; reikia %2=&quot;...&quot;</translation>
    </message>
    <message>
        <source>%1=&quot;%2&quot;: expected a whole number from %3 to %4</source>
        <translation>%1=&quot;%2&quot;: turi būti sveikasis skaičius nuo %3 iki %4</translation>
    </message>
    <message>
        <source>%1=&quot;%2&quot;: expected true or false</source>
        <translation>%1=&quot;%2&quot;: turi būti true arba false</translation>
    </message>
    <message>
        <source>&lt;action type=&quot;%1&quot;&gt;: expected type mqtt, http, serial, program, speak, message or sound</source>
        <translation>&lt;action type=&quot;%1&quot;&gt;: tipas turi būti mqtt, http, serial, program, speak, message arba sound</translation>
    </message>
    <message>
        <source>deadman=&quot;%1&quot; is shorter than repeat=&quot;%2&quot;: the action would stop before it repeats</source>
        <translation>deadman=&quot;%1&quot; trumpesnis už repeat=&quot;%2&quot;: veiksmas sustotų dar nepasikartojęs</translation>
    </message>
    <message>
        <source>topic=&quot;%1&quot;: wildcards (# +) cannot be published to</source>
        <translation>topic=&quot;%1&quot;: į temas su pakaitos simboliais (# +) skelbti negalima</translation>
    </message>
    <message>
        <source>method=&quot;%1&quot;: expected one of %2</source>
        <translation>method=&quot;%1&quot;: turi būti vienas iš %2</translation>
    </message>
    <message>
        <source>url=&quot;%1&quot;: expected an http:// or https:// address</source>
        <translation>url=&quot;%1&quot;: turi būti http:// arba https:// adresas</translation>
    </message>
    <message>
        <source>&lt;header&gt; needs a name=&quot;...&quot; without &apos;:&apos; or line breaks</source>
        <translation>&lt;header&gt; reikia name=&quot;...&quot; be &apos;:&apos; ir eilučių lūžių</translation>
    </message>
    <message>
        <source>&lt;action type=&quot;serial&quot;&gt; needs exactly one of hex=&quot;A0 01 01 A2&quot; or text=&quot;...&quot;</source>
        <translation>&lt;action type=&quot;serial&quot;&gt; reikia lygiai vieno iš hex=&quot;A0 01 01 A2&quot; arba text=&quot;...&quot;</translation>
    </message>
    <message>
        <source>hex=&quot;%1&quot;: expected pairs of hex digits such as &quot;A0 01 01 A2&quot;</source>
        <translation>hex=&quot;%1&quot;: turi būti šešioliktainių skaitmenų poros, pvz., &quot;A0 01 01 A2&quot;</translation>
    </message>
    <message>
        <source>&lt;action type=&quot;message&quot;&gt; needs text=&quot;...&quot;</source>
        <translation>&lt;action type=&quot;message&quot;&gt; reikia text=&quot;...&quot;</translation>
    </message>
    <message>
        <source>&lt;%1&gt; is not known in &lt;actions&gt;; expected &lt;mqtt&gt; or &lt;speech&gt;</source>
        <translation>&lt;%1&gt; elemente &lt;actions&gt; nežinomas; turi būti &lt;mqtt&gt; arba &lt;speech&gt;</translation>
    </message>
    <message>
        <source>&lt;mqtt&gt; needs host=&quot;...&quot; (the broker&apos;s name or address)</source>
        <translation>&lt;mqtt&gt; reikia host=&quot;...&quot; (tarpininko pavadinimo arba adreso)</translation>
    </message>
    <message>
        <source>password=&quot;...&quot; without username=&quot;...&quot;</source>
        <translation>password=&quot;...&quot; be username=&quot;...&quot;</translation>
    </message>
    <message>
        <source>output=&quot;%1&quot;: expected audio or file</source>
        <translation>output=&quot;%1&quot;: turi būti audio arba file</translation>
    </message>
    <message>
        <source>output=&quot;file&quot; needs dir=&quot;...&quot; (where the WAV files go)</source>
        <translation>output=&quot;file&quot; reikia dir=&quot;...&quot; (kur dėti WAV failus)</translation>
    </message>
</context>
<context>
    <name>quadrobot::actions::ActionRunner</name>
    <message>
        <source>no result within %1 ms</source>
        <translation>per %1 ms rezultato nėra</translation>
    </message>
    <message>
        <source>shown on screen</source>
        <translation>parodyta ekrane</translation>
    </message>
    <message>
        <source>no MQTT broker configured (&lt;actions&gt;&lt;mqtt host=&quot;...&quot;/&gt;)</source>
        <translation>nesukonfigūruotas MQTT tarpininkas (&lt;actions&gt;&lt;mqtt host=&quot;...&quot;/&gt;)</translation>
    </message>
    <message>
        <source>%1 did not answer in time</source>
        <translation>%1 laiku neatsakė</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>negalima atverti %1: %2</translation>
    </message>
    <message>
        <source>%1 bytes written</source>
        <translation>įrašyta baitų: %1</translation>
    </message>
    <message>
        <source>serial error: %1</source>
        <translation>nuosekliojo prievado klaida: %1</translation>
    </message>
    <message>
        <source>crashed</source>
        <translation>nulūžo</translation>
    </message>
    <message>
        <source>exit code %1%2</source>
        <translation>išėjimo kodas %1%2</translation>
    </message>
    <message>
        <source>exit code 0</source>
        <translation>išėjimo kodas 0</translation>
    </message>
    <message>
        <source>cannot start %1: %2</source>
        <translation>negalima paleisti %1: %2</translation>
    </message>
    <message>
        <source>sound file %1 does not exist</source>
        <translation>garso failo %1 nėra</translation>
    </message>
    <message>
        <source>no audio output device</source>
        <translation>nėra garso išvesties įrenginio</translation>
    </message>
    <message>
        <source>cannot play the sound</source>
        <translation>negalima groti garso</translation>
    </message>
</context>
<context>
    <name>quadrobot::actions::ActionService</name>
    <message>
        <source>spoken</source>
        <translation>pasakyta</translation>
    </message>
    <message>
        <source>sound played</source>
        <translation>garsas paleistas</translation>
    </message>
    <message>
        <source>done</source>
        <translation>atlikta</translation>
    </message>
    <message>
        <source>shown</source>
        <translation>parodyta</translation>
    </message>
    <message>
        <source>sent</source>
        <translation>išsiųsta</translation>
    </message>
    <message>
        <source>when=&quot;%1&quot;: expected select, stop, confirmed or cancelled</source>
        <translation>when=&quot;%1&quot;: turi būti select, stop, confirmed arba cancelled</translation>
    </message>
    <message>
        <source>when=&quot;confirmed&quot;/&quot;cancelled&quot; on &quot;%1&quot; needs next=&quot;...&quot; naming a YesNoSelector screen (next=&quot;%2&quot;)</source>
        <translation>when=&quot;confirmed&quot;/&quot;cancelled&quot; elementui &quot;%1&quot; reikia next=&quot;...&quot; su YesNoSelector ekranu (next=&quot;%2&quot;)</translation>
    </message>
    <message>
        <source>Nothing to say yet: type first</source>
        <translation>Kol kas nėra ką pasakyti: pirmiausia surinkite tekstą</translation>
    </message>
    <message>
        <source>Speak</source>
        <translation>Sakyti</translation>
    </message>
    <message>
        <source>confirmation</source>
        <translation>patvirtinimas</translation>
    </message>
    <message>
        <source>cancellation</source>
        <translation>atšaukimas</translation>
    </message>
    <message>
        <source>%1: running - keep selecting</source>
        <translation>%1: veikia – toliau rinkitės</translation>
    </message>
    <message>
        <source>%1: running - release to stop</source>
        <translation>%1: veikia – atleiskite, kad sustotų</translation>
    </message>
    <message>
        <source>%1: stopped</source>
        <translation>%1: sustabdyta</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <extracomment>%1 the item (&quot;Call nurse&quot;), %2 &quot;confirmation&quot; or &quot;cancellation&quot;</extracomment>
        <translation>%1 – %2</translation>
    </message>
    <message>
        <source>✔ %1: %2</source>
        <translation>✔ %1: %2</translation>
    </message>
    <message>
        <source>✖ %1: failed - %2</source>
        <translation>✖ %1: nepavyko – %2</translation>
    </message>
    <message>
        <source>✖ %1: no answer - %2</source>
        <translation>✖ %1: nėra atsakymo – %2</translation>
    </message>
</context>
<context>
    <name>quadrobot::actions::MqttClient</name>
    <message>
        <source>MQTT: cannot create a client (out of memory?)</source>
        <translation>MQTT: negalima sukurti kliento (trūksta atminties?)</translation>
    </message>
    <message>
        <source>MQTT TLS: the file %1 does not exist</source>
        <translation>MQTT TLS: failo %1 nėra</translation>
    </message>
    <message>
        <source>MQTT TLS: %1</source>
        <translation>MQTT TLS: %1</translation>
    </message>
    <message>
        <source>MQTT publish to %1 failed: %2</source>
        <translation>MQTT paskelbti į %1 nepavyko: %2</translation>
    </message>
    <message>
        <source>published to %1</source>
        <translation>paskelbta į %1</translation>
    </message>
    <message>
        <source>MQTT broker %1 not connected%2; still retrying</source>
        <translation>MQTT tarpininkas %1 neprijungtas%2; vis bandoma</translation>
    </message>
    <message>
        <source>MQTT broker %1 did not acknowledge %2 within %3 ms</source>
        <translation>MQTT tarpininkas %1 nepatvirtino %2 per %3 ms</translation>
    </message>
</context>
<context>
    <name>quadrobot::actions::Speaker</name>
    <message>
        <source>espeak-ng could not start (is espeak-ng-data installed?)</source>
        <translation>espeak-ng nepasileido (ar įdiegtas espeak-ng-data?)</translation>
    </message>
    <message>
        <source>espeak-ng has no voice &quot;%1&quot; (try en, en-us, lt)</source>
        <translation>espeak-ng neturi balso &quot;%1&quot; (bandykite en, en-us, lt)</translation>
    </message>
    <message>
        <source>espeak-ng could not speak the text (error %1)</source>
        <translation>espeak-ng nepavyko ištarti teksto (klaida %1)</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>negalima rašyti %1: %2</translation>
    </message>
    <message>
        <source>no audio output device; the text is on the screen</source>
        <translation>nėra garso išvesties įrenginio; tekstas rodomas ekrane</translation>
    </message>
    <message>
        <source>the audio device %1 cannot play %2 Hz mono</source>
        <translation>garso įrenginys %1 negali groti %2 Hz mono</translation>
    </message>
    <message>
        <source>audio output failed (error %1)</source>
        <translation>garso išvestis sutriko (klaida %1)</translation>
    </message>
</context>
<context>
    <name>quadrobot::desktop::DesktopService</name>
    <message>
        <source>Typing and pointing in other applications does not work: %1</source>
        <translation>Rašymas ir žymeklio valdymas kitose programose neveikia: %1</translation>
    </message>
</context>
<context>
    <name>quadrobot::desktop::MouseScreen</name>
    <message>
        <source>Moving the pointer is not set up</source>
        <translation>Žymeklio valdymas nenustatytas</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Tinklelis</translation>
    </message>
    <message>
        <source>Click</source>
        <translation>Spustelėti</translation>
    </message>
    <message>
        <source>Double click</source>
        <translation>Dukart spustelėti</translation>
    </message>
    <message>
        <source>Right click</source>
        <translation>Dešinysis spustelėjimas</translation>
    </message>
    <message>
        <source>Middle click</source>
        <translation>Vidurinis spustelėjimas</translation>
    </message>
    <message>
        <source>Drop</source>
        <translation>Paleisti</translation>
    </message>
    <message>
        <source>Drag</source>
        <translation>Tempti</translation>
    </message>
    <message>
        <source>Scroll up</source>
        <translation>Slinkti aukštyn</translation>
    </message>
    <message>
        <source>Scroll down</source>
        <translation>Slinkti žemyn</translation>
    </message>
    <message>
        <source>Keyboard</source>
        <translation>Klaviatūra</translation>
    </message>
    <message>
        <source>Exit</source>
        <translation>Išeiti</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Atgal</translation>
    </message>
    <message>
        <source>Cell %1</source>
        <translation>Langelis %1</translation>
    </message>
    <message>
        <source>Not done: %1</source>
        <translation>Neatlikta: %1</translation>
    </message>
</context>
<context>
    <name>quadrobot::desktop::OsKeyboardScreen</name>
    <message>
        <source>Typing into other applications is not set up</source>
        <translation>Rašymas į kitas programas nenustatytas</translation>
    </message>
    <message>
        <source>Enter</source>
        <translation>Įvesti</translation>
    </message>
    <message>
        <source>Sent: %1</source>
        <translation>Išsiųsta: %1</translation>
    </message>
    <message>
        <source>Not sent: %1</source>
        <translation>Neišsiųsta: %1</translation>
    </message>
</context>
<context>
    <name>quadrobot::devicekit::StreamRecorder</name>
    <message>
        <source>size limit of %1 bytes reached</source>
        <translation>pasiekta %1 baitų dydžio riba</translation>
    </message>
</context>
<context>
    <name>quadrobot::devicekit::StreamReplayer</name>
    <message>
        <source>cannot open the recording (%1)</source>
        <translation>negalima atverti įrašo (%1)</translation>
    </message>
    <message>
        <source>not a Quadrobot device recording (%1)</source>
        <translation>tai ne Quadrobot įrenginio įrašas (%1)</translation>
    </message>
    <message>
        <source>no header</source>
        <translation>nėra antraštės</translation>
    </message>
    <message>
        <source>not a Quadrobot device recording (no &quot;format&quot;:&quot;%1&quot; header)</source>
        <translation>tai ne Quadrobot įrenginio įrašas (nėra antraštės &quot;format&quot;:&quot;%1&quot;)</translation>
    </message>
    <message>
        <source>recording format %1; this Quadrobot reads up to %2</source>
        <translation>įrašo formatas %1; ši Quadrobot versija skaito iki %2</translation>
    </message>
    <message>
        <source>this is a recording of a %1 device, not of %2</source>
        <translation>tai %1 įrenginio įrašas, o ne %2</translation>
    </message>
    <message>
        <source>not an object</source>
        <translation>ne objektas</translation>
    </message>
    <message>
        <source>&quot;b64&quot; is not base64</source>
        <translation>&quot;b64&quot; nėra base64</translation>
    </message>
    <message>
        <source>no b64, text, open, lost or end field</source>
        <translation>nėra lauko b64, text, open, lost ar end</translation>
    </message>
    <message>
        <source>empty file, not a Quadrobot device recording</source>
        <translation>tuščias failas, ne Quadrobot įrenginio įrašas</translation>
    </message>
</context>
<context>
    <name>quadrobot::evdevswitch::EvdevSwitchHandler</name>
    <message>
        <source>Switch: looking for %1</source>
        <translation>Jungiklis: ieškoma %1</translation>
    </message>
    <message>
        <source>Switch: no input device matches &quot;%1&quot; — plug it in (the devices found are listed in the log); retrying in %2 s</source>
        <translation>Jungiklis: nė vienas įvesties įrenginys neatitinka „%1“ – prijunkite jį (rasti įrenginiai išvardyti žurnale); bandoma vėl po %2 s</translation>
    </message>
    <message>
        <source>Switch: no permission to read %1 (%2) — the administrator must give this user access to it (docs/computer-control.md, &quot;Switches&quot;); retrying in %3 s</source>
        <translation>Jungiklis: nėra teisės skaityti %1 (%2) – administratorius turi suteikti šiam naudotojui prieigą (docs/computer-control.md, „Switches“); bandoma vėl po %3 s</translation>
    </message>
    <message>
        <source>Switch: cannot open %1 (%2); retrying in %3 s</source>
        <translation>Jungiklis: negalima atverti %1 (%2); bandoma vėl po %3 s</translation>
    </message>
    <message>
        <source>Switch: %1 connected</source>
        <translation>Jungiklis: %1 prijungtas</translation>
    </message>
    <message>
        <source>Switch: %1 connected, but another program holds it: its presses also reach other applications</source>
        <translation>Jungiklis: %1 prijungtas, bet jį laiko kita programa: jo paspaudimai pasiekia ir kitas programas</translation>
    </message>
    <message>
        <source>Switch: %1 unplugged — reconnecting in %2 s</source>
        <translation>Jungiklis: %1 atjungtas – bandoma prisijungti po %2 s</translation>
    </message>
</context>
<context>
    <name>quadrobot::facegesture</name>
    <message>
        <source>no such device — plug the camera in</source>
        <translation>tokio įrenginio nėra – prijunkite kamerą</translation>
    </message>
    <message>
        <source>permission denied — the user must be in the &quot;video&quot; group</source>
        <translation>prieiga draudžiama – naudotojas turi priklausyti grupei „video“</translation>
    </message>
    <message>
        <source>it does not deliver pictures (in use by another program?)</source>
        <translation>ji neteikia vaizdo (gal ją naudoja kita programa?)</translation>
    </message>
</context>
<context>
    <name>quadrobot::facegesture::FaceCalibration</name>
    <message>
        <source>Look at the screen and relax your face</source>
        <translation>Žiūrėkite į ekraną ir atpalaiduokite veidą</translation>
    </message>
    <message>
        <source>%1 — and hold it</source>
        <translation>%1 – ir išlaikykite</translation>
    </message>
    <message>
        <source>Calibration finished</source>
        <translation>Kalibravimas baigtas</translation>
    </message>
    <message>
        <source>Get ready: %1</source>
        <translation>Pasiruoškite: %1</translation>
    </message>
    <message>
        <source>%1: I could not see your face long enough — try again</source>
        <translation>%1: nepakankamai ilgai mačiau jūsų veidą – bandykite dar kartą</translation>
    </message>
    <message>
        <source>%1: I could not tell it from your resting face (rest %2, gesture %3) — the old setting stays; try a bigger movement or another gesture</source>
        <translation>%1: negalėjau atskirti nuo jūsų ramaus veido (ramybė %2, gestas %3) – lieka senasis nustatymas; bandykite didesnį judesį arba kitą gestą</translation>
    </message>
    <message>
        <source>%1: threshold %2 (resting face %3, gesture %4)</source>
        <translation>%1: slenkstis %2 (ramus veidas %3, gestas %4)</translation>
    </message>
</context>
<context>
    <name>quadrobot::facegesture::FaceGestureHandler</name>
    <message>
        <source>Face camera: %1 — looking for a face</source>
        <translation>Veido kamera: %1 – ieškoma veido</translation>
    </message>
    <message>
        <source>Face camera: %1; retrying in %2 s</source>
        <translation>Veido kamera: %1; bandoma vėl po %2 s</translation>
    </message>
    <message>
        <source>Face camera: %1</source>
        <translation>Veido kamera: %1</translation>
    </message>
    <message>
        <source>Face camera: the video %1 has ended (%2 frames)</source>
        <translation>Veido kamera: vaizdo įrašas %1 baigėsi (%2 kadrų)</translation>
    </message>
    <message>
        <source>Face camera: %1: %2</source>
        <translation>Veido kamera: %1: %2</translation>
    </message>
    <message>
        <source>Face camera: opening %1 and loading the face models</source>
        <translation>Veido kamera: atveriama %1 ir įkeliami veido modeliai</translation>
    </message>
    <message>
        <source>Face camera: cannot replay %1</source>
        <translation>Veido kamera: negalima pakartoti %1</translation>
    </message>
    <message>
        <source>Face camera: replaying %1 (recorded from %2 at %3)</source>
        <translation>Veido kamera: kartojamas %1 (įrašyta iš %2, %3)</translation>
    </message>
    <message>
        <source>Face camera: %1 (recorded)</source>
        <translation>Veido kamera: %1 (įrašas)</translation>
    </message>
    <message>
        <source>Face camera: replay of %1 finished</source>
        <translation>Veido kamera: %1 pakartojimas baigtas</translation>
    </message>
</context>
<context>
    <name>quadrobot::facegesture::FaceSetupController</name>
    <message>
        <source>off</source>
        <translation>išjungta</translation>
    </message>
    <message>
        <source>moves forward</source>
        <translation>pereina pirmyn</translation>
    </message>
    <message>
        <source>moves back</source>
        <translation>grįžta atgal</translation>
    </message>
    <message>
        <source>selects</source>
        <translation>pasirenka</translation>
    </message>
    <message>
        <source>centres the pointer</source>
        <translation>centruoja žymeklį</translation>
    </message>
    <message>
        <source>pauses the pointer</source>
        <translation>sustabdo žymeklį</translation>
    </message>
    <message>
        <source>Waiting for the camera</source>
        <translation>Laukiama kameros</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Kalibruoti</translation>
    </message>
    <message>
        <source>Centre the pointer</source>
        <translation>Centruoti žymeklį</translation>
    </message>
    <message>
        <source>Save the calibration</source>
        <translation>Įrašyti kalibravimą</translation>
    </message>
    <message>
        <source>Calibration cancelled; the settings are as before.</source>
        <translation>Kalibravimas atšauktas; nustatymai tokie patys kaip anksčiau.</translation>
    </message>
    <message>
        <source>%1 frames/s, camera thread %2 % of one core</source>
        <translation>%1 kadrų/s, kameros srautas – %2 % vieno branduolio</translation>
    </message>
    <message>
        <source>Nothing to save.</source>
        <translation>Nėra ko įrašyti.</translation>
    </message>
    <message>
        <source>Try the gestures now; Save keeps these settings.</source>
        <translation>Dabar išbandykite gestus; „Įrašyti“ išsaugo šiuos nustatymus.</translation>
    </message>
</context>
<context>
    <name>quadrobot::facegesture::FrameWorker</name>
    <message>
        <source>cannot read the video %1: no such file</source>
        <translation>negalima skaityti vaizdo įrašo %1: tokio failo nėra</translation>
    </message>
    <message>
        <source>cannot read the video %1: it is not a video file this computer can decode, or it is damaged</source>
        <translation>negalima skaityti vaizdo įrašo %1: tai ne vaizdo failas, kurį šis kompiuteris gali iškoduoti, arba jis sugadintas</translation>
    </message>
    <message>
        <source>video %1 (%2×%3, %4 frames/s)</source>
        <translation>vaizdo įrašas %1 (%2×%3, %4 kadrų/s)</translation>
    </message>
    <message>
        <source>cannot open the camera %1: %2</source>
        <translation>negalima atverti kameros %1: %2</translation>
    </message>
    <message>
        <source>camera %1 (%2×%3)</source>
        <translation>kamera %1 (%2×%3)</translation>
    </message>
    <message>
        <source>cannot read the video %1: it has no picture that can be decoded (damaged or truncated)</source>
        <translation>negalima skaityti vaizdo įrašo %1: jame nėra iškoduojamo vaizdo (sugadintas arba nukirptas)</translation>
    </message>
    <message>
        <source>the video ends after %1 of its %2 frames (truncated?)</source>
        <translation>vaizdo įrašas baigiasi po %1 iš %2 kadrų (nukirptas?)</translation>
    </message>
    <message>
        <source>the camera %1 stopped delivering pictures</source>
        <translation>kamera %1 nustojo teikti vaizdą</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::CalibrationPanel</name>
    <message>
        <source>&lt;b&gt;Calibrate the projector&lt;/b&gt; (quadrobot-calibrate on recorded captures; on success the file is set as &lt;i&gt;calibration&lt;/i&gt;)</source>
        <translation>&lt;b&gt;Projektoriaus kalibravimas&lt;/b&gt; (quadrobot-calibrate su įrašytais kadrais; pavykus failas nustatomas kaip &lt;i&gt;calibration&lt;/i&gt;)</translation>
    </message>
    <message>
        <source>&amp;Method:</source>
        <translation>&amp;Metodas:</translation>
    </message>
    <message>
        <source>capture folders, separated by spaces</source>
        <translation>kadrų aplankai, atskirti tarpais</translation>
    </message>
    <message>
        <source>&amp;Capture folders:</source>
        <translation>&amp;Kadrų aplankai:</translation>
    </message>
    <message>
        <source>&amp;Board (cols x rows):</source>
        <translation>&amp;Lenta (stulpeliai x eilutės):</translation>
    </message>
    <message>
        <source>S&amp;quare / spacing (mm):</source>
        <translation>Lang&amp;elis / tarpas (mm):</translation>
    </message>
    <message>
        <source>&amp;Projector (W x H px):</source>
        <translation>&amp;Projektorius (plotis x aukštis px):</translation>
    </message>
    <message>
        <source>&amp;Output file:</source>
        <translation>&amp;Rezultato failas:</translation>
    </message>
    <message>
        <source>more options, e.g. --graycode-step 2</source>
        <translation>daugiau parinkčių, pvz., --graycode-step 2</translation>
    </message>
    <message>
        <source>More opt&amp;ions:</source>
        <translation>Daugiau parink&amp;čių:</translation>
    </message>
    <message>
        <source>&amp;Run calibration</source>
        <translation>&amp;Kalibruoti</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>S&amp;tabdyti</translation>
    </message>
    <message>
        <source>Not run yet.</source>
        <translation>Dar nepaleista.</translation>
    </message>
    <message>
        <source>Calibration could not start: %1 (%2)</source>
        <translation>Kalibravimas nepasileido: %1 (%2)</translation>
    </message>
    <message>
        <source>Calibrating…</source>
        <translation>Kalibruojama…</translation>
    </message>
    <message>
        <source>Calibrated: %1 is now this device&apos;s calibration file.</source>
        <translation>Sukalibruota: %1 dabar yra šio įrenginio kalibravimo failas.</translation>
    </message>
    <message>
        <source>Calibration stopped.</source>
        <translation>Kalibravimas sustabdytas.</translation>
    </message>
    <message>
        <source>Calibration failed (exit %1): %2</source>
        <translation>Kalibravimas nepavyko (išėjimo kodas %1): %2</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::ConfigModel</name>
    <message>
        <source>plugin &quot;%1&quot; is not installed on this computer; the app will skip it</source>
        <translation>papildinys &quot;%1&quot; šiame kompiuteryje neįdiegtas; programa jį praleis</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is a %2 plugin, not a %3</source>
        <translation>&quot;%1&quot; yra %2 papildinys, o ne %3</translation>
    </message>
    <message>
        <source>%1 has no parameter &quot;%2&quot;; kept, but unused</source>
        <translation>%1 neturi parametro &quot;%2&quot;; paliktas, bet nenaudojamas</translation>
    </message>
    <message>
        <source>nothing loaded</source>
        <translation>niekas neįkelta</translation>
    </message>
    <message>
        <source>id &quot;%1&quot; is used twice</source>
        <translation>id &quot;%1&quot; naudojamas du kartus</translation>
    </message>
    <message>
        <source>TextInput &quot;%1&quot; needs layout=&quot;...&quot; (page 7 Keyboards: Use this layout)</source>
        <translation>TextInput &quot;%1&quot; reikia layout=&quot;...&quot; (7 puslapis „Klaviatūros“: „Naudoti šį išdėstymą“)</translation>
    </message>
    <message numerus="yes">
        <source>Not saved: %n problem(s). %1</source>
        <extracomment>%n how many problems, %1 the first of them</extracomment>
        <translation>
            <numerusform>Neįrašyta: %n problema. %1</numerusform>
            <numerusform>Neįrašyta: %n problemos. %1</numerusform>
            <numerusform>Neįrašyta: %n problemų. %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Saved %1 (previous version kept as %2.bak)</source>
        <translation>Įrašyta %1 (ankstesnė versija išsaugota kaip %2.bak)</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::DevicesPage</name>
    <message>
        <source>&amp;Input devices (checked ones are used)</source>
        <translation>&amp;Įvesties įrenginiai (naudojami pažymėtieji)</translation>
    </message>
    <message>
        <source>Input devices</source>
        <translation>Įvesties įrenginiai</translation>
    </message>
    <message>
        <source>Device type to add</source>
        <translation>Pridedamo įrenginio tipas</translation>
    </message>
    <message>
        <source>&amp;Add device</source>
        <translation>&amp;Pridėti įrenginį</translation>
    </message>
    <message>
        <source>&amp;Remove</source>
        <translation>Pa&amp;šalinti</translation>
    </message>
    <message>
        <source>Move &amp;up</source>
        <translation>Perkelti &amp;aukštyn</translation>
    </message>
    <message>
        <source>Move &amp;down</source>
        <translation>Perkelti ž&amp;emyn</translation>
    </message>
    <message>
        <source>Combining devices</source>
        <translation>Įrenginių derinimas</translation>
    </message>
    <message>
        <source>&amp;Fuser:</source>
        <translation>&amp;Jungtuvas:</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(nėra)</translation>
    </message>
    <message>
        <source>&amp;Word prediction:</source>
        <translation>Žo&amp;džių spėjimas:</translation>
    </message>
    <message>
        <source>No device. Choose a device type and press Add device.</source>
        <translation>Įrenginių nėra. Pasirinkite įrenginio tipą ir spauskite „Pridėti įrenginį“.</translation>
    </message>
    <message>
        <source>not installed here</source>
        <translation>čia neįdiegtas</translation>
    </message>
    <message>
        <source>Device &amp;name (id):</source>
        <translation>Įrenginio &amp;pavadinimas (id):</translation>
    </message>
    <message>
        <source>  ⚠ problem</source>
        <translation>  ⚠ problema</translation>
    </message>
    <message>
        <source>Open the &amp;set-up screen (live picture, calibration)…</source>
        <translation>Atverti &amp;sąrankos ekraną (tiesioginis vaizdas, kalibravimas)…</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::FieldEditors</name>
    <message>
        <source>HID device</source>
        <translation>HID įrenginys</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::FieldMessage</name>
    <message>
        <source>Note: </source>
        <translation>Pastaba: </translation>
    </message>
    <message>
        <source>Problem: </source>
        <translation>Problema: </translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::KeyboardCanvas</name>
    <message>
        <source>Keyboard keys</source>
        <translation>Klaviatūros klavišai</translation>
    </message>
    <message>
        <source>No keys yet: Ctrl+Insert adds a row.</source>
        <translation>Klavišų dar nėra: Ctrl+Insert prideda eilutę.</translation>
    </message>
    <message>
        <source>(empty)</source>
        <translation>(tuščia)</translation>
    </message>
    <message>
        <source>Delete
(added)</source>
        <translation>Trinti
(pridėtas)</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::KeyboardPreview</name>
    <message>
        <source>Try the keyboard</source>
        <translation>Išbandykite klaviatūrą</translation>
    </message>
    <message>
        <source>The app could not load this layout:
%1</source>
        <translation>Programa negalėjo įkelti šio išdėstymo:
%1</translation>
    </message>
    <message>
        <source>(type here: Right/Left move, Space selects)</source>
        <translation>(rinkite čia: dešinė/kairė rodyklė juda, tarpas pasirenka)</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::KeywordTableEditor</name>
    <message>
        <source>Move forward (next item)</source>
        <translation>Pirmyn (kitas elementas)</translation>
    </message>
    <message>
        <source>Move back (previous item)</source>
        <translation>Atgal (ankstesnis elementas)</translation>
    </message>
    <message>
        <source>Select the current item</source>
        <translation>Pasirinkti dabartinį elementą</translation>
    </message>
    <message>
        <source>Keyword</source>
        <translation>Raktinis žodis</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>Komanda</translation>
    </message>
    <message>
        <source>The word or short phrase the patient says, in any language</source>
        <translation>Žodis ar trumpa frazė, kurią taria pacientas, bet kuria kalba</translation>
    </message>
    <message>
        <source>Keywords and their commands</source>
        <translation>Raktiniai žodžiai ir jų komandos</translation>
    </message>
    <message>
        <source>&amp;Add keyword</source>
        <translation>&amp;Pridėti raktinį žodį</translation>
    </message>
    <message>
        <source>Remove keyword</source>
        <translation>Pašalinti raktinį žodį</translation>
    </message>
    <message>
        <source>Command of keyword %1</source>
        <translation>Raktinio žodžio %1 komanda</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::LayoutEditorPage</name>
    <message>
        <source>&amp;Layout file:</source>
        <translation>&amp;Išdėstymo failas:</translation>
    </message>
    <message>
        <source>&amp;Open another…</source>
        <translation>&amp;Atverti kitą…</translation>
    </message>
    <message>
        <source>Copy as &amp;new:</source>
        <translation>Kopijuoti kaip &amp;naują:</translation>
    </message>
    <message>
        <source>file name, e.g. t9-large</source>
        <translation>failo vardas, pvz., t9-didele</translation>
    </message>
    <message>
        <source>C&amp;reate</source>
        <translation>&amp;Sukurti</translation>
    </message>
    <message>
        <source>N&amp;ame:</source>
        <translation>&amp;Pavadinimas:</translation>
    </message>
    <message>
        <source>&amp;Multi-tap (T9)</source>
        <translation>&amp;Daugkartinis paspaudimas (T9)</translation>
    </message>
    <message>
        <source>&amp;Timeout:</source>
        <translation>&amp;Laukimo laikas:</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>A second tap on a key within this time gives its next character</source>
        <translation>Antras to paties klavišo paspaudimas per šį laiką duoda kitą jo ženklą</translation>
    </message>
    <message>
        <source>Keys on the keyboard:</source>
        <translation>Klavišai klaviatūroje:</translation>
    </message>
    <message>
        <source>&amp;Space</source>
        <translation>&amp;Tarpas</translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation>T&amp;rinti</translation>
    </message>
    <message>
        <source>&amp;Clear</source>
        <translation>&amp;Valyti</translation>
    </message>
    <message>
        <source>E&amp;xit</source>
        <translation>&amp;Išeiti</translation>
    </message>
    <message>
        <source>S&amp;peak</source>
        <translation>&amp;Sakyti</translation>
    </message>
    <message>
        <source>Arrows: choose a key · Ctrl+arrows: move it · Ctrl+Shift+Up/Down: move the row · Insert: new key · Ctrl+Insert: new row · Delete: remove</source>
        <translation>Rodyklės: pasirinkti klavišą · Ctrl+rodyklės: perkelti jį · Ctrl+Shift+aukštyn/žemyn: perkelti eilutę · Insert: naujas klavišas · Ctrl+Insert: nauja eilutė · Delete: pašalinti</translation>
    </message>
    <message>
        <source>Add key</source>
        <translation>Pridėti klavišą</translation>
    </message>
    <message>
        <source>Add row</source>
        <translation>Pridėti eilutę</translation>
    </message>
    <message>
        <source>Remove key</source>
        <translation>Pašalinti klavišą</translation>
    </message>
    <message>
        <source>◀</source>
        <translation>◀</translation>
    </message>
    <message>
        <source>▶</source>
        <translation>▶</translation>
    </message>
    <message>
        <source>Row up</source>
        <translation>Eilutė aukštyn</translation>
    </message>
    <message>
        <source>Row down</source>
        <translation>Eilutė žemyn</translation>
    </message>
    <message>
        <source>Selected key</source>
        <translation>Pasirinktas klavišas</translation>
    </message>
    <message>
        <source>Text</source>
        <translation>Tekstas</translation>
    </message>
    <message>
        <source>Space</source>
        <translation>Tarpas</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Trinti</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Valyti</translation>
    </message>
    <message>
        <source>Exit</source>
        <translation>Išeiti</translation>
    </message>
    <message>
        <source>Speak</source>
        <translation>Sakyti</translation>
    </message>
    <message>
        <source>Act&amp;ion:</source>
        <translation>&amp;Veiksmas:</translation>
    </message>
    <message>
        <source>typed text; on multi-tap the group, e.g. abc2</source>
        <translation>renkamas tekstas; daugkartiniam paspaudimui – grupė, pvz., abc2</translation>
    </message>
    <message>
        <source>C&amp;haracters:</source>
        <translation>Ž&amp;enklai:</translation>
    </message>
    <message>
        <source>shown on the key; empty: the characters</source>
        <translation>rodoma ant klavišo; tuščia – ženklai</translation>
    </message>
    <message>
        <source>La&amp;bel:</source>
        <translation>&amp;Užrašas:</translation>
    </message>
    <message>
        <source>Used by</source>
        <translation>Naudoja</translation>
    </message>
    <message>
        <source>&amp;Use this layout</source>
        <translation>&amp;Naudoti šį išdėstymą</translation>
    </message>
    <message>
        <source>Scr&amp;een:</source>
        <translation>&amp;Ekranas:</translation>
    </message>
    <message>
        <source>Delete &amp;follows the last selected key</source>
        <translation>Trynimas &amp;eina po paskutinio pasirinkto klavišo</translation>
    </message>
    <message>
        <source>deleteAfterLastKey: after each key the Delete key comes next, one step away (thesis 3.5.16)</source>
        <translation>deleteAfterLastKey: po kiekvieno klavišo kitas yra trynimo klavišas, per vieną žingsnį (disertacijos 3.5.16 sk.)</translation>
    </message>
    <message>
        <source>Try it (Right/Left: move, Space: select)</source>
        <translation>Išbandykite (dešinė/kairė: judėti, tarpas: pasirinkti)</translation>
    </message>
    <message>
        <source>Open a keyboard layout</source>
        <translation>Atverti klaviatūros išdėstymą</translation>
    </message>
    <message>
        <source>Layouts (*.xml)</source>
        <translation>Išdėstymai (*.xml)</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a usable file name (letters, digits, space, - _ .)</source>
        <translation>&quot;%1&quot; netinka failo vardui (raidės, skaitmenys, tarpas, - _ .)</translation>
    </message>
    <message>
        <source>%1 exists already: choose another name</source>
        <translation>%1 jau yra: pasirinkite kitą vardą</translation>
    </message>
    <message>
        <source>space</source>
        <translation>tarpas</translation>
    </message>
    <message>
        <source>Taps give %1, then %2 again</source>
        <translation>Paspaudimai duoda %1, paskui vėl %2</translation>
    </message>
    <message>
        <source>Types &quot;%1&quot;</source>
        <translation>Renka „%1“</translation>
    </message>
    <message>
        <source>Types a space</source>
        <translation>Renka tarpą</translation>
    </message>
    <message>
        <source>Removes the last character</source>
        <translation>Ištrina paskutinį ženklą</translation>
    </message>
    <message>
        <source>Removes all the text</source>
        <translation>Ištrina visą tekstą</translation>
    </message>
    <message>
        <source>Says the typed text aloud</source>
        <translation>Garsiai pasako surinktą tekstą</translation>
    </message>
    <message>
        <source>Leaves the keyboard (the text is kept)</source>
        <translation>Išeina iš klaviatūros (tekstas išsaugomas)</translation>
    </message>
    <message>
        <source>No TextInput screen yet: add one on page 2.</source>
        <translation>TextInput ekrano dar nėra: pridėkite jį 2 puslapyje.</translation>
    </message>
    <message>
        <source>Screen &quot;%1&quot; uses this layout.</source>
        <translation>Ekranas „%1“ naudoja šį išdėstymą.</translation>
    </message>
    <message>
        <source>Screen &quot;%1&quot; has no layout yet.</source>
        <translation>Ekranas „%1“ dar neturi išdėstymo.</translation>
    </message>
    <message>
        <source>Screen &quot;%1&quot; uses %2.</source>
        <translation>Ekranas „%1“ naudoja %2.</translation>
    </message>
    <message>
        <source>Key for the application</source>
        <translation>Klavišas programai</translation>
    </message>
    <message>
        <source>Modifier (Ctrl, Alt, Shift)</source>
        <translation>Modifikatorius (Ctrl, Alt, Shift)</translation>
    </message>
    <message>
        <source>Send the text</source>
        <translation>Siųsti tekstą</translation>
    </message>
    <message>
        <source>Return, BackSpace, Tab, Left, F5…; a modifier: ctrl, alt, shift, super</source>
        <translation>Return, BackSpace, Tab, Left, F5…; modifikatorius: ctrl, alt, shift, super</translation>
    </message>
    <message>
        <source>&amp;Key name:</source>
        <translation>&amp;Klavišo pavadinimas:</translation>
    </message>
    <message>
        <source>Presses %1 in the application that has the focus (OsKeyboard only)</source>
        <translation>Paspaudžia %1 aktyvioje programoje (tik OsKeyboard)</translation>
    </message>
    <message>
        <source>Holds %1 for the next key; twice: stays on (OsKeyboard only)</source>
        <translation>Laiko %1 nuspaustą kitam klavišui; du kartus – lieka įjungtas (tik OsKeyboard)</translation>
    </message>
    <message>
        <source>Types the whole text into the application (OsKeyboard, text box mode)</source>
        <translation>Įveda visą tekstą į programą (OsKeyboard, teksto lauko režimas)</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::LayoutModel</name>
    <message>
        <source>expected the root element &lt;layout&gt;, found &lt;%1&gt;</source>
        <translation>šakninis elementas turi būti &lt;layout&gt;, rastas &lt;%1&gt;</translation>
    </message>
    <message>
        <source>nothing loaded</source>
        <translation>niekas neįkelta</translation>
    </message>
    <message>
        <source>cannot check the layout: %1</source>
        <translation>negalima patikrinti išdėstymo: %1</translation>
    </message>
    <message>
        <source>%1: no Delete key: the app adds one at the end of the last row</source>
        <translation>%1: nėra trynimo klavišo: programa jį pridės paskutinės eilutės gale</translation>
    </message>
    <message>
        <source>%1: no Exit key: the patient cannot leave this keyboard</source>
        <translation>%1: nėra išėjimo klavišo: pacientas negalės išeiti iš šios klaviatūros</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is in two groups (&quot;%3&quot; and &quot;%4&quot;)</source>
        <translation>%1: &quot;%2&quot; yra dviejose grupėse (&quot;%3&quot; ir &quot;%4&quot;)</translation>
    </message>
    <message>
        <source>Layout not saved: %1</source>
        <translation>Išdėstymas neįrašytas: %1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Įrašyta %1</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::ListEditorPage</name>
    <message>
        <source>&amp;List file:</source>
        <translation>&amp;Sąrašo failas:</translation>
    </message>
    <message>
        <source>&amp;Open another…</source>
        <translation>&amp;Atverti kitą…</translation>
    </message>
    <message>
        <source>&amp;New list…</source>
        <translation>&amp;Naujas sąrašas…</translation>
    </message>
    <message>
        <source>&amp;Title:</source>
        <translation>&amp;Antraštė:</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <source>Grid &amp;rows:</source>
        <translation>Tinklelio &amp;eilutės:</translation>
    </message>
    <message>
        <source>c&amp;olumns:</source>
        <translation>st&amp;ulpeliai:</translation>
    </message>
    <message>
        <source>background image (CustomList), optional</source>
        <translation>fono paveikslėlis (CustomList), nebūtinas</translation>
    </message>
    <message>
        <source>&amp;Background:</source>
        <translation>&amp;Fonas:</translation>
    </message>
    <message>
        <source>List items</source>
        <translation>Sąrašo elementai</translation>
    </message>
    <message>
        <source>Add item</source>
        <translation>Pridėti elementą</translation>
    </message>
    <message>
        <source>Add sub-item</source>
        <translation>Pridėti poelementį</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Pašalinti</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Aukštyn</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>Žemyn</translation>
    </message>
    <message>
        <source>Into sub-list</source>
        <translation>Į posąrašį</translation>
    </message>
    <message>
        <source>Out of sub-list</source>
        <translation>Iš posąrašio</translation>
    </message>
    <message>
        <source>Selected item</source>
        <translation>Pasirinktas elementas</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Pavadinimas:</translation>
    </message>
    <message>
        <source>Choose &amp;image…</source>
        <translation>Iš &amp;failo…</translation>
    </message>
    <message>
        <source>I&amp;mage:</source>
        <translation>Pa&amp;veikslėlis:</translation>
    </message>
    <message>
        <source>Preview:</source>
        <translation>Peržiūra:</translation>
    </message>
    <message>
        <source>Ne&amp;xt screen:</source>
        <translation>&amp;Kitas ekranas:</translation>
    </message>
    <message>
        <source>spoken / logged instead of the name</source>
        <translation>sakoma ir rašoma į žurnalą vietoj pavadinimo</translation>
    </message>
    <message>
        <source>&amp;Say:</source>
        <translation>&amp;Sakyti:</translation>
    </message>
    <message>
        <source>Regions over the background (custom list)</source>
        <translation>Sritys ant fono (laisvas sąrašas)</translation>
    </message>
    <message>
        <source>PageUp/PageDown: region, arrows: move, Shift+arrows: resize, Insert: place an item that has no region.</source>
        <translation>PageUp/PageDown: sritis, rodyklės: perkelti, Shift+rodyklės: keisti dydį, Insert: padėti elementą, kuris neturi srities.</translation>
    </message>
    <message>
        <source>Open a list</source>
        <translation>Atverti sąrašą</translation>
    </message>
    <message>
        <source>Lists (*.xml)</source>
        <translation>Sąrašai (*.xml)</translation>
    </message>
    <message>
        <source>New list</source>
        <translation>Naujas sąrašas</translation>
    </message>
    <message>
        <source>Choose an image</source>
        <translation>Pasirinkite paveikslėlį</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.svg)</source>
        <translation>Paveikslėliai (*.png *.jpg *.jpeg *.svg)</translation>
    </message>
    <message>
        <source>no image</source>
        <translation>nėra paveikslėlio</translation>
    </message>
    <message>
        <source>image not found</source>
        <translation>paveikslėlis nerastas</translation>
    </message>
    <message>
        <source>New item</source>
        <translation>Naujas elementas</translation>
    </message>
    <message>
        <source>Choose s&amp;ymbol…</source>
        <translation>&amp;Simbolis…</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::ListModel</name>
    <message>
        <source>expected the root element &lt;list&gt;, found &lt;%1&gt;</source>
        <translation>šakninis elementas turi būti &lt;list&gt;, rastas &lt;%1&gt;</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Pavadinimas</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Paveikslėlis</translation>
    </message>
    <message>
        <source>Next screen</source>
        <translation>Kitas ekranas</translation>
    </message>
    <message>
        <source>Say</source>
        <translation>Sakyti</translation>
    </message>
    <message>
        <source>nothing loaded</source>
        <translation>niekas neįkelta</translation>
    </message>
    <message>
        <source>cannot check the list: %1</source>
        <translation>negalima patikrinti sąrašo: %1</translation>
    </message>
    <message>
        <source>warning: </source>
        <translation>įspėjimas: </translation>
    </message>
    <message>
        <source>List not saved: %1</source>
        <translation>Sąrašas neįrašytas: %1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Įrašyta %1</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::MainWindow</name>
    <message>
        <source>&amp;Reload from disk</source>
        <translation>Įkelti iš &amp;disko</translation>
    </message>
    <message>
        <source>&amp;Keep my version</source>
        <translation>Palikti &amp;mano versiją</translation>
    </message>
    <message>
        <source>&amp;Merge both…</source>
        <translation>&amp;Sujungti abi…</translation>
    </message>
    <message>
        <source>1 Devices</source>
        <translation>1 Įrenginiai</translation>
    </message>
    <message>
        <source>2 Screens and style</source>
        <translation>2 Ekranai ir stilius</translation>
    </message>
    <message>
        <source>3 Lists</source>
        <translation>3 Sąrašai</translation>
    </message>
    <message>
        <source>4 Try it</source>
        <translation>4 Išbandyti</translation>
    </message>
    <message>
        <source>5 Profiles</source>
        <translation>5 Profiliai</translation>
    </message>
    <message>
        <source>6 Report</source>
        <translation>6 Ataskaita</translation>
    </message>
    <message>
        <source>7 Keyboards</source>
        <translation>7 Klaviatūros</translation>
    </message>
    <message>
        <source>Save (Ctrl+S)</source>
        <translation>Įrašyti (Ctrl+S)</translation>
    </message>
    <message>
        <source>Reload (F5)</source>
        <translation>Įkelti iš naujo (F5)</translation>
    </message>
    <message>
        <source>Apply to running app (Ctrl+R)</source>
        <translation>Pritaikyti veikiančiai programai (Ctrl+R)</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>Negalima atverti %1: %2</translation>
    </message>
    <message numerus="yes">
        <source>%n problem(s) to fix before saving. First: %1</source>
        <translation>
            <numerusform>Prieš įrašant reikia ištaisyti %n problemą. Pirmoji: %1</numerusform>
            <numerusform>Prieš įrašant reikia ištaisyti %n problemas. Pirmoji: %1</numerusform>
            <numerusform>Prieš įrašant reikia ištaisyti %n problemų. Pirmoji: %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Valid, with %n note(s).</source>
        <translation>
            <numerusform>Tinkama, su %n pastaba.</numerusform>
            <numerusform>Tinkama, su %n pastabomis.</numerusform>
            <numerusform>Tinkama, su %n pastabų.</numerusform>
        </translation>
    </message>
    <message>
        <source>Valid.</source>
        <translation>Tinkama.</translation>
    </message>
    <message>
        <source>Quadrobot Settings — %1%2</source>
        <translation>Quadrobot nustatymai — %1%2</translation>
    </message>
    <message>
        <source> (unsaved)</source>
        <translation> (neįrašyta)</translation>
    </message>
    <message>
        <source>Editing %1</source>
        <translation>Redaguojama %1</translation>
    </message>
    <message>
        <source>%1 was changed by another program; reloaded.</source>
        <translation>%1 pakeitė kita programa; įkelta iš naujo.</translation>
    </message>
    <message>
        <source>%1 was changed by another program. Reload drops your edits; Keep saves yours (the other version becomes %1.bak).</source>
        <translation>%1 pakeitė kita programa. „Įkelti iš disko“ atmeta jūsų pakeitimus; „Palikti mano versiją“ įrašo jūsiškę (kita versija tampa %1.bak).</translation>
    </message>
    <message>
        <source> Merge combines both and asks about the fields changed on both sides.</source>
        <translation> „Sujungti“ sujungia abi ir paklausia apie laukus, pakeistus abiejose pusėse.</translation>
    </message>
    <message>
        <source>Cannot merge %1: %2. Reload it or keep yours.</source>
        <translation>Negalima sujungti %1: %2. Įkelkite jį iš naujo arba palikite savo versiją.</translation>
    </message>
    <message>
        <source>Merge cancelled: nothing was changed.</source>
        <translation>Sujungimas atšauktas: niekas nepakeista.</translation>
    </message>
    <message>
        <source>Cannot merge %1: both versions removed its root element.</source>
        <translation>Negalima sujungti %1: abi versijos pašalino jo šakninį elementą.</translation>
    </message>
    <message numerus="yes">
        <source>Merged with the version on disk and saved (%n file(s); the version on disk is kept as .bak).</source>
        <translation>
            <numerusform>Sujungta su versija diske ir įrašyta (%n failas; versija diske išsaugota kaip .bak).</numerusform>
            <numerusform>Sujungta su versija diske ir įrašyta (%n failai; versija diske išsaugota kaip .bak).</numerusform>
            <numerusform>Sujungta su versija diske ir įrašyta (%n failų; versija diske išsaugota kaip .bak).</numerusform>
        </translation>
    </message>
    <message>
        <source>The running app applied %1: %2</source>
        <translation>Veikianti programa pritaikė %1: %2</translation>
    </message>
    <message>
        <source>The running app kept its previous configuration: %1</source>
        <translation>Veikianti programa paliko ankstesnę konfigūraciją: %1</translation>
    </message>
    <message>
        <source>Saved. No running app uses this file now; it reads it when it starts.</source>
        <translation>Įrašyta. Šiuo metu jokia veikianti programa šio failo nenaudoja; programa jį perskaitys paleista.</translation>
    </message>
    <message>
        <source>Reloaded %1 from disk.</source>
        <translation>%1 įkelta iš disko iš naujo.</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Neįrašyti pakeitimai</translation>
    </message>
    <message>
        <source>Save the changes before closing?</source>
        <translation>Įrašyti pakeitimus prieš uždarant?</translation>
    </message>
    <message>
        <source>About (F1)</source>
        <translation>Apie (F1)</translation>
    </message>
    <message>
        <source>About Quadrobot</source>
        <translation>Apie Quadrobot</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::MergeDialog</name>
    <message>
        <source>Merge %1</source>
        <translation>Sujungti %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1 was changed by another program while you were editing it.&lt;/b&gt;&lt;br&gt;%2 change(s) on disk and %3 of yours combine on their own. The fields below were changed on both sides: choose one version of each — &lt;b&gt;Left&lt;/b&gt; or &lt;b&gt;M&lt;/b&gt; keeps yours, &lt;b&gt;Right&lt;/b&gt; or &lt;b&gt;T&lt;/b&gt; takes the one on disk, &lt;b&gt;Space&lt;/b&gt; switches. The result is checked before it is saved; the file on disk is kept as %1.bak.</source>
        <translation>&lt;b&gt;Kol redagavote %1, jį pakeitė kita programa.&lt;/b&gt;&lt;br&gt;Pakeitimai diske (%2) ir jūsų pakeitimai (%3) susijungia patys. Toliau išvardyti laukai pakeisti abiejose pusėse: kiekvienam pasirinkite vieną versiją — &lt;b&gt;kairė rodyklė&lt;/b&gt; arba &lt;b&gt;M&lt;/b&gt; palieka jūsiškę, &lt;b&gt;dešinė rodyklė&lt;/b&gt; arba &lt;b&gt;T&lt;/b&gt; paima esančią diske, &lt;b&gt;tarpas&lt;/b&gt; perjungia. Prieš įrašant rezultatas patikrinamas; failas diske išsaugomas kaip %1.bak.</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Laukas</translation>
    </message>
    <message>
        <source>Your version</source>
        <translation>Jūsų versija</translation>
    </message>
    <message>
        <source>On disk</source>
        <translation>Diske</translation>
    </message>
    <message>
        <source>Use</source>
        <translation>Naudoti</translation>
    </message>
    <message>
        <source>On disk at %1</source>
        <translation>Diske %1</translation>
    </message>
    <message>
        <source>&amp;Merge and save</source>
        <translation>&amp;Sujungti ir įrašyti</translation>
    </message>
    <message>
        <source>✔ yours</source>
        <translation>✔ jūsų</translation>
    </message>
    <message>
        <source>✔ on disk</source>
        <translation>✔ diske</translation>
    </message>
    <message>
        <source>choose</source>
        <translation>pasirinkite</translation>
    </message>
    <message numerus="yes">
        <source>%n field(s) still to choose.</source>
        <translation>
            <numerusform>Dar reikia pasirinkti %n lauką.</numerusform>
            <numerusform>Dar reikia pasirinkti %n laukus.</numerusform>
            <numerusform>Dar reikia pasirinkti %n laukų.</numerusform>
        </translation>
    </message>
    <message>
        <source>Every field is decided: Ctrl+Return merges and saves.</source>
        <translation>Visi laukai nuspręsti: Ctrl+Enter sujungia ir įrašo.</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::ParameterEditor</name>
    <message>
        <source>Press a key…</source>
        <translation>Paspauskite…</translation>
    </message>
    <message>
        <source>Waiting for a key (Esc cancels)…</source>
        <translation>Laukiama klavišo (Esc atšaukia)…</translation>
    </message>
    <message>
        <source>on</source>
        <translation>įjungta</translation>
    </message>
    <message>
        <source>device path, e.g. /dev/hidraw3</source>
        <translation>įrenginio kelias, pvz., /dev/hidraw3</translation>
    </message>
    <message>
        <source>host:port, e.g. 127.0.0.1:6555</source>
        <translation>kompiuteris:prievadas, pvz., 127.0.0.1:6555</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Pasirinkti…</translation>
    </message>
    <message>
        <source>Choose colour…</source>
        <translation>Pasirinkti spalvą…</translation>
    </message>
    <message>
        <source>device name, vvvv:pppp or /dev/input/by-id/…</source>
        <translation>įrenginio pavadinimas, vvvv:pppp arba /dev/input/by-id/…</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::ProfileStore</name>
    <message>
        <source>%1 does not exist</source>
        <translation>%1 nėra</translation>
    </message>
    <message>
        <source>cannot copy %1 to %2</source>
        <translation>negalima nukopijuoti %1 į %2</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: a profile name uses letters, digits, spaces, &apos;-&apos;, &apos;_&apos; and &apos;.&apos;, starts with a letter or digit, at most 64 characters</source>
        <translation>&quot;%1&quot;: profilio pavadinime gali būti raidės, skaitmenys, tarpai, &apos;-&apos;, &apos;_&apos; ir &apos;.&apos;, jis prasideda raide ar skaitmeniu ir yra ne ilgesnis kaip 64 ženklai</translation>
    </message>
    <message>
        <source>a profile named &quot;%1&quot; already exists</source>
        <translation>profilis &quot;%1&quot; jau yra</translation>
    </message>
    <message>
        <source>%1 has no %2 to start from</source>
        <translation>%1 neturi %2, nuo kurio būtų galima pradėti</translation>
    </message>
    <message>
        <source>there is no profile named &quot;%1&quot;</source>
        <translation>profilio &quot;%1&quot; nėra</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is the current profile; switch to another first</source>
        <translation>&quot;%1&quot; yra dabartinis profilis; pirmiausia perjunkite į kitą</translation>
    </message>
    <message>
        <source>cannot read %1: %2</source>
        <translation>negalima perskaityti %1: %2</translation>
    </message>
    <message>
        <source>%1 is too large to be a profile</source>
        <translation>%1 per didelis, kad būtų profilis</translation>
    </message>
    <message>
        <source>%1: not a profile bundle (JSON error at byte %2: %3)</source>
        <translation>%1: tai ne profilio paketas (JSON klaida ties baitu %2: %3)</translation>
    </message>
    <message>
        <source>%1 is not a Quadrobot profile bundle</source>
        <translation>%1 nėra Quadrobot profilio paketas</translation>
    </message>
    <message>
        <source>%1 was made by a newer Settings (bundle version %2)</source>
        <translation>%1 sukurtas naujesne nustatymų programos versija (paketo versija %2)</translation>
    </message>
    <message>
        <source>a profile named &quot;%1&quot; already exists; import it under another name</source>
        <translation>profilis &quot;%1&quot; jau yra; importuokite jį kitu pavadinimu</translation>
    </message>
    <message>
        <source>%1: unsafe file path &quot;%2&quot; in the bundle</source>
        <translation>%1: pakete nesaugus failo kelias &quot;%2&quot;</translation>
    </message>
    <message>
        <source>%1 has no %2</source>
        <translation>%1 neturi %2</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>negalima rašyti %1: %2</translation>
    </message>
    <message>
        <source>cannot create %1</source>
        <translation>negalima sukurti %1</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::ProfilesPage</name>
    <message>
        <source>&amp;Patients&apos; profiles:</source>
        <translation>&amp;Pacientų profiliai:</translation>
    </message>
    <message>
        <source>name for New, Copy or Import, e.g. Ana Petraitė</source>
        <translation>pavadinimas naujam, kopijuojamam ar importuojamam profiliui, pvz., Ana Petraitė</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Pavadinimas:</translation>
    </message>
    <message>
        <source>&amp;New profile</source>
        <translation>&amp;Naujas profilis</translation>
    </message>
    <message>
        <source>&amp;Copy selected</source>
        <translation>&amp;Kopijuoti pasirinktą</translation>
    </message>
    <message>
        <source>&amp;Use and edit selected</source>
        <translation>Na&amp;udoti ir redaguoti pasirinktą</translation>
    </message>
    <message>
        <source>E&amp;xport…</source>
        <translation>&amp;Eksportuoti…</translation>
    </message>
    <message>
        <source>&amp;Import…</source>
        <translation>&amp;Importuoti…</translation>
    </message>
    <message>
        <source>Export profile</source>
        <translation>Eksportuoti profilį</translation>
    </message>
    <message>
        <source>Quadrobot profiles (*.json)</source>
        <translation>Quadrobot profiliai (*.json)</translation>
    </message>
    <message>
        <source>Import profile</source>
        <translation>Importuoti profilį</translation>
    </message>
    <message>
        <source>%1   (current)</source>
        <translation>%1   (dabartinis)</translation>
    </message>
    <message>
        <source>Profiles are kept in %1. The app starts with the current one: quadrobot --config &quot;%1/&lt;name&gt;/quadrobot.xml&quot;.</source>
        <translation>Profiliai laikomi aplanke %1. Programa paleidžiama su dabartiniu: quadrobot --config &quot;%1/&lt;pavadinimas&gt;/quadrobot.xml&quot;.</translation>
    </message>
    <message>
        <source>Created &quot;%1&quot; from the standard configuration.</source>
        <translation>Profilis „%1“ sukurtas iš standartinės konfigūracijos.</translation>
    </message>
    <message>
        <source>Copied &quot;%1&quot; to &quot;%2&quot;.</source>
        <translation>Profilis „%1“ nukopijuotas į „%2“.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is now the current profile.</source>
        <translation>Dabar dabartinis profilis yra „%1“.</translation>
    </message>
    <message>
        <source>Exported &quot;%1&quot; to %2.</source>
        <translation>Profilis „%1“ eksportuotas į %2.</translation>
    </message>
    <message>
        <source>Imported &quot;%1&quot;.</source>
        <translation>Profilis „%1“ importuotas.</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::RegionCanvas</name>
    <message>
        <source>Regions over the background image</source>
        <translation>Sritys ant fono paveikslėlio</translation>
    </message>
    <message>
        <source>Set a background image for the list to place its items over it.</source>
        <translation>Nustatykite sąrašui fono paveikslėlį, kad ant jo galėtumėte išdėstyti elementus.</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::ReportPage</name>
    <message>
        <source>The usage report shows, per device and device combination, commands per minute, time per selection and corrections, task times, text entry and device health — from this patient&apos;s session logs.</source>
        <translation>Naudojimo ataskaita kiekvienam įrenginiui ir įrenginių deriniui parodo komandas per minutę, pasirinkimo trukmę ir taisymus, užduočių laikus, teksto rinkimą ir įrenginių būklę — pagal šio paciento seansų žurnalus.</translation>
    </message>
    <message>
        <source>&amp;Make and open the report</source>
        <translation>&amp;Sudaryti ir atverti ataskaitą</translation>
    </message>
    <message>
        <source>&amp;Open the latest report</source>
        <translation>&amp;Atverti naujausią ataskaitą</translation>
    </message>
    <message>
        <source>There is no report yet: make one first.</source>
        <translation>Ataskaitos dar nėra: pirmiausia ją sudarykite.</translation>
    </message>
    <message>
        <source>Logs: %1
Report: %2</source>
        <translation>Žurnalai: %1
Ataskaita: %2</translation>
    </message>
    <message>
        <source>No session logs in %1 yet.</source>
        <translation>Aplanke %1 seansų žurnalų dar nėra.</translation>
    </message>
    <message>
        <source>The report could not be written: %1</source>
        <translation>Ataskaitos įrašyti nepavyko: %1</translation>
    </message>
    <message>
        <source>Report of %1 sessions (%2 events) written to %3</source>
        <translation>Ataskaita įrašyta į %3 (seansų: %1, įvykių: %2)</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::ScreensPage</name>
    <message>
        <source>Style</source>
        <translation>Stilius</translation>
    </message>
    <message>
        <source>&amp;Theme:</source>
        <translation>&amp;Tema:</translation>
    </message>
    <message>
        <source>&amp;Font size:</source>
        <translation>&amp;Šrifto dydis:</translation>
    </message>
    <message>
        <source>C&amp;hoose colour…</source>
        <translation>Pasirinkti spal&amp;vą…</translation>
    </message>
    <message>
        <source>Highlight &amp;colour:</source>
        <translation>Paryškinimo &amp;spalva:</translation>
    </message>
    <message>
        <source>Highlight &amp;width:</source>
        <translation>Paryškinimo &amp;plotis:</translation>
    </message>
    <message>
        <source>F&amp;ull screen</source>
        <translation>&amp;Visas ekranas</translation>
    </message>
    <message>
        <source>Scan speed is the AutoScroll device&apos;s interval (Devices). Dwell and scan options of a screen are its attributes (right).</source>
        <translation>Skenavimo sparta – tai AutoScroll įrenginio intervalas (Įrenginiai). Ekrano užlaikymo ir skenavimo parinktys – jo atributai (dešinėje).</translation>
    </message>
    <message>
        <source>Logging</source>
        <translation>Žurnalas</translation>
    </message>
    <message>
        <source>&amp;Log level:</source>
        <translation>Žurnalo &amp;lygis:</translation>
    </message>
    <message>
        <source>Shown to the patient:</source>
        <translation>Rodoma pacientui:</translation>
    </message>
    <message>
        <source>Show the log &amp;viewer bar</source>
        <translation>Rodyti žurnalo &amp;juostą</translation>
    </message>
    <message>
        <source>the per-user data folder</source>
        <translation>naudotojo duomenų aplankas</translation>
    </message>
    <message>
        <source>Choose f&amp;older…</source>
        <translation>Pasirinkti a&amp;planką…</translation>
    </message>
    <message>
        <source>Log f&amp;older:</source>
        <translation>Žurnalo ap&amp;lankas:</translation>
    </message>
    <message>
        <source>Screens</source>
        <translation>Ekranai</translation>
    </message>
    <message>
        <source>&amp;Start screen:</source>
        <translation>Pradžios &amp;ekranas:</translation>
    </message>
    <message>
        <source>new screen id</source>
        <translation>naujo ekrano id</translation>
    </message>
    <message>
        <source>Add scr&amp;een</source>
        <translation>Pridėti ekran&amp;ą</translation>
    </message>
    <message>
        <source>Remove screen</source>
        <translation>Pašalinti ekraną</translation>
    </message>
    <message>
        <source>Move up</source>
        <translation>Perkelti aukštyn</translation>
    </message>
    <message>
        <source>Move down</source>
        <translation>Perkelti žemyn</translation>
    </message>
    <message>
        <source>Screen &amp;attributes (F2 edits a value):</source>
        <translation>Ekrano &amp;atributai (F2 – redaguoti reikšmę):</translation>
    </message>
    <message>
        <source>Attribute</source>
        <translation>Atributas</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Reikšmė</translation>
    </message>
    <message>
        <source>new attribute, e.g. dwellTime</source>
        <translation>naujas atributas, pvz., dwellTime</translation>
    </message>
    <message>
        <source>Add a&amp;ttribute</source>
        <translation>Pridėti a&amp;tributą</translation>
    </message>
    <message>
        <source>Remove attribute</source>
        <translation>Pašalinti atributą</translation>
    </message>
    <message>
        <source>Log folder</source>
        <translation>Žurnalo aplankas</translation>
    </message>
    <message>
        <source>Automatic (the computer&apos;s language)</source>
        <translation>Automatiškai (kompiuterio kalba)</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Kalba:</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::SymbolPicker</name>
    <message>
        <source>Choose a symbol</source>
        <translation>Pasirinkite simbolį</translation>
    </message>
    <message>
        <source>&amp;Find a symbol by a word (English or Lithuanian):</source>
        <translation>&amp;Ieškoti simbolio pagal žodį (anglų ar lietuvių kalba):</translation>
    </message>
    <message>
        <source>No symbol set is installed next to this configuration; choose an image file.</source>
        <translation>Šalia šios konfigūracijos simbolių rinkinys neįdiegtas; pasirinkite paveikslėlio failą.</translation>
    </message>
    <message>
        <source>Other image &amp;file…</source>
        <translation>Kitas paveikslėlio &amp;failas…</translation>
    </message>
    <message numerus="yes">
        <source>%n symbol(s) found</source>
        <translation>
            <numerusform>Rastas %n simbolis</numerusform>
            <numerusform>Rasti %n simboliai</numerusform>
            <numerusform>Rasta %n simbolių</numerusform>
        </translation>
    </message>
    <message>
        <source>Choose an image</source>
        <translation>Pasirinkite paveikslėlį</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.svg)</source>
        <translation>Paveikslėliai (*.png *.jpg *.jpeg *.svg)</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::SymbolSet</name>
    <message>
        <source>no symbol set in %1 (%2)</source>
        <translation>%1 nėra simbolių rinkinio (%2)</translation>
    </message>
    <message>
        <source>%1 has no &quot;file&quot; and &quot;en&quot; columns</source>
        <translation>%1 neturi stulpelių &quot;file&quot; ir &quot;en&quot;</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::TryItPanel</name>
    <message>
        <source>Start the configured devices without saving and watch what each one sends. Use the switch, look, blow or speak as the patient would. Key switches react to keys pressed in this window.</source>
        <translation>Paleiskite sukonfigūruotus įrenginius neįrašę ir stebėkite, ką kiekvienas siunčia. Naudokite jungiklį, žiūrėkite, pūskite ar kalbėkite kaip pacientas. Klavišų jungikliai reaguoja į šiame lange spaudžiamus klavišus.</translation>
    </message>
    <message>
        <source>&amp;Start devices</source>
        <translation>&amp;Paleisti įrenginius</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>S&amp;tabdyti</translation>
    </message>
    <message>
        <source>C&amp;lear</source>
        <translation>&amp;Išvalyti</translation>
    </message>
    <message>
        <source>Stopped.</source>
        <translation>Sustabdyta.</translation>
    </message>
    <message>
        <source>Time (ms)</source>
        <translation>Laikas (ms)</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Įrenginys</translation>
    </message>
    <message>
        <source>Plugin</source>
        <translation>Papildinys</translation>
    </message>
    <message>
        <source>What</source>
        <translation>Kas</translation>
    </message>
    <message>
        <source>Commands received</source>
        <translation>Gautos komandos</translation>
    </message>
    <message>
        <source>The configuration has problems; fix the fields marked in red first.</source>
        <translation>Konfigūracijoje yra problemų; pirmiausia ištaisykite raudonai pažymėtus laukus.</translation>
    </message>
    <message>
        <source>No device could be started. %1</source>
        <translation>Nepavyko paleisti nė vieno įrenginio. %1</translation>
    </message>
    <message>
        <source>Running: %1.%2</source>
        <translation>Veikia: %1.%2</translation>
    </message>
    <message>
        <source>%1 suppressed by the fuser: %2</source>
        <translation>%1 jungtuvas nuslopino: %2</translation>
    </message>
    <message>
        <source>device %1 %2</source>
        <translation>įrenginys %1 %2</translation>
    </message>
    <message>
        <source>could not start: %1</source>
        <translation>nepavyko paleisti: %1</translation>
    </message>
    <message>
        <source>Set-up screen: %1</source>
        <translation>Sąrankos ekranas: %1</translation>
    </message>
    <message>
        <source>%1 has no set-up screen.</source>
        <translation>%1 neturi sąrankos ekrano.</translation>
    </message>
    <message>
        <source>%1 is not running (see the messages above).</source>
        <translation>%1 neveikia (žr. pranešimus aukščiau).</translation>
    </message>
    <message>
        <source>Set-up: %1</source>
        <translation>Sąranka: %1</translation>
    </message>
    <message>
        <source>The set-up screen could not be shown: %1</source>
        <translation>Sąrankos ekrano parodyti nepavyko: %1</translation>
    </message>
    <message>
        <source>Not kept: %1 is no longer in the configuration</source>
        <translation>Neišlaikyta: %1 nebėra konfigūracijoje</translation>
    </message>
    <message>
        <source>Put into the configuration (%1); press Save (Ctrl+S) to keep it.</source>
        <translation>Įrašyta į konfigūraciją (%1); paspauskite „Įrašyti“ (Ctrl+S), kad išliktų.</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::WatchedFile</name>
    <message>
        <source>cannot read %1: %2</source>
        <translation>negalima perskaityti %1: %2</translation>
    </message>
    <message>
        <source>%1 was changed by another program since it was opened. Reload it, merge both versions, or keep yours.</source>
        <translation>%1 po atvėrimo pakeitė kita programa. Įkelkite jį iš naujo, sujunkite abi versijas arba palikite savo.</translation>
    </message>
</context>
<context>
    <name>quadrobot::settings::XmlMerge</name>
    <message>
        <source>(not set)</source>
        <translation>(nenustatyta)</translation>
    </message>
    <message>
        <source>(removed)</source>
        <translation>(pašalinta)</translation>
    </message>
    <message numerus="yes">
        <source>&gt; with %n element(s) inside</source>
        <translation>
            <numerusform>&gt; su %n elementu viduje</numerusform>
            <numerusform>&gt; su %n elementais viduje</numerusform>
            <numerusform>&gt; su %n elementų viduje</numerusform>
        </translation>
    </message>
    <message>
        <source>cannot read the version on disk: %1</source>
        <translation>negalima perskaityti versijos diske: %1</translation>
    </message>
</context>
</TS>
