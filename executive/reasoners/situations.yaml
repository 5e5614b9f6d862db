# Everyday situations that call for each object of the vocabulary, in the words of the person who
# has the need and without the object's name. The embedded reasoner embeds every sentence with
# MiniLM and scores an object by its best sentence (``EmbeddedReasoner._use_scores``), so a problem
# stated in an instruction ("my fingers can't grab this sliver of wood") reaches the object that
# solves it when no knowledge-base context speaks of it.
#
# General commonsense, written on 2026-12-15 for the whole vocabulary at once (2-4 sentences per
# object; people are never fetched and have none) by writers who read only vocabulary.txt and the
# ``uses`` of knowledge.yaml: no evaluation set, test or benchmark instruction was read. Keys are
# canonical vocabulary names (``knowledge.load_situations`` checks them).
situations:
  "jacket":
    - "it's a bit chilly this evening and I'm heading out"
    - "I need something to throw on over my shirt before going out"
    - "the wind picked up and my arms are cold on the walk"
  "coat":
    - "it's cold outside and I need to bundle up before I leave"
    - "I'm going out into the autumn chill for a long walk"
    - "our guest is shivering and about to walk home in the cold"
  "rain jacket":
    - "it's drizzling and I need to stay dry on my bike ride"
    - "the forecast says showers all afternoon during our hike"
    - "I don't want my clothes soaked while walking the dog in the rain"
  "winter coat":
    - "it's minus ten degrees out and snowing heavily"
    - "I'm freezing and have to wait outside in the snow for an hour"
    - "we're going to the ski resort and it will be bitterly cold"
  "windbreaker":
    - "it's not cold but the wind is really strong on the beach"
    - "I'm going for a jog along the windy coast"
    - "the gusts on the hilltop are cutting right through my shirt"
  "leather jacket":
    - "I want to look cool and edgy for the rock concert tonight"
    - "I'm riding on the back of a motorbike and want some protection"
    - "I want a stylish biker look for going out with friends"
  "denim jacket":
    - "I want a casual layer to go with my jeans on a mild spring day"
    - "I need something light and casual to wear to the festival"
  "blazer":
    - "I want to look smart but not too formal at the office"
    - "I have a job interview and need to look polished over my shirt"
    - "I'm giving a presentation and want to look professional"
  "suit":
    - "I'm going to a wedding and need to dress formally"
    - "I have an important business meeting with the board today"
    - "we're attending a funeral this afternoon and need formal clothes"
  "vest":
    - "I want an extra sleeveless layer over my shirt to look dapper"
    - "I want to keep my chest warm but leave my arms free"
  "sweater":
    - "I'm a little cold sitting in the living room"
    - "it's a cool autumn day and I want something warm and knitted"
    - "the office air conditioning is making me shiver"
  "cardigan":
    - "I'm slightly chilly and want something I can button up"
    - "grandma feels a draft and wants a knitted layer she can open"
    - "I need a light warm layer I can take off easily indoors"
  "hoodie":
    - "I want something cosy and casual with a hood to lounge in"
    - "it's cool outside and I want to pull up a hood over my head"
    - "I'm going for an evening jog and want a warm top"
  "sweatshirt":
    - "I want a comfy warm top for lounging on the sofa"
    - "I'm heading to the gym and want something warm for the warm-up"
  "t-shirt":
    - "it's a hot summer day and I want something light to wear"
    - "I need a clean casual top to wear around the house"
    - "I spilled coffee on my top and need a fresh casual one"
  "shirt":
    - "I need a collared top with buttons for work today"
    - "I want to look neat for lunch with my in-laws"
    - "my top is wrinkled and I need something with a collar"
  "dress shirt":
    - "I need something crisp and white to wear under my suit"
    - "I'm wearing a tie tonight and need something formal underneath"
  "polo shirt":
    - "I'm playing golf this afternoon and need a collared top"
    - "the dress code is smart casual and I want a short-sleeved collar"
  "blouse":
    - "she needs a light elegant top for the office"
    - "I want something pretty and feminine to wear with my skirt"
  "tank top":
    - "it's sweltering hot and I want my arms bare"
    - "I'm heading to the gym and want a sleeveless top"
  "dress":
    - "my daughter wants to look pretty for the summer party"
    - "I want a one-piece outfit for the garden party this afternoon"
    - "I'm going on a date and want to wear something feminine"
  "evening gown":
    - "I'm attending a black tie gala tonight and need a long formal outfit"
    - "she is walking the red carpet at the charity ball"
    - "the invitation says formal evening wear for ladies"
  "skirt":
    - "I want something feminine to wear below my blouse"
    - "it's warm and I'd like something breezy around my legs"
  "jeans":
    - "I want something casual and blue for a relaxed day out"
    - "I need sturdy casual trousers for running errands"
  "trousers":
    - "I need something to cover my legs before going out"
    - "my legs are cold and I only have shorts on"
    - "I need long bottoms for the office today"
  "shorts":
    - "it's really hot and my legs are sweating in long trousers"
    - "we're going to the beach and I want cool bottoms"
    - "I'm playing football in the park on a warm afternoon"
  "leggings":
    - "I'm going to a yoga class and need stretchy bottoms"
    - "I want something tight and comfortable to wear under my dress"
  "sweatpants":
    - "I want to lounge on the sofa in comfortable bottoms"
    - "I'm going for a morning jog and want soft comfortable trousers"
  "pajamas":
    - "it's bedtime and I need something to sleep in"
    - "the kids are getting ready for bed after their bath"
    - "I'm staying the night at a friend's house and need nightwear"
  "bathrobe":
    - "I just got out of the shower and want to wrap up warm"
    - "I want something soft to wear while I have my morning coffee"
    - "I'm dripping wet after my bath and feel chilly"
  "swimsuit":
    - "we're going to the pool this afternoon"
    - "I want to go for a dip in the sea"
    - "my daughter has a swimming lesson after school"
  "wetsuit":
    - "I'm going surfing and the sea is freezing cold"
    - "I'm going scuba diving in cold water tomorrow"
  "overalls":
    - "I'm about to paint the garage and don't want to ruin my clothes"
    - "I'm working on the car engine and will get covered in grease"
  "apron":
    - "I'm cooking and don't want tomato sauce splashing on my shirt"
    - "I'm baking cookies and keep getting flour on my clothes"
    - "the kids are doing messy painting at the kitchen table"
  "uniform":
    - "my son needs his school outfit for tomorrow morning"
    - "I'm starting my shift and have to wear the company outfit"
  "costume":
    - "we're going to a Halloween party and need to dress up"
    - "my daughter wants to dress up as a princess for the school play"
    - "the theme of the party is superheroes"
  "socks":
    - "my bare feet are rubbing inside my shoes"
    - "my feet are cold on the floor in the morning"
    - "I'm getting dressed and need something for my feet"
  "wool socks":
    - "my toes are freezing in this cold house"
    - "I'm going hiking in winter and need thick warm foot layers"
  "underwear":
    - "I just showered and need fresh clothes to wear under my jeans"
    - "I'm packing a clean change of undergarments for the trip"
  "tie":
    - "I need to finish off my formal outfit around my collar"
    - "the dress code at the office says men must wear neckwear"
  "bow tie":
    - "I want a little knotted bow at my collar for the gala"
    - "the formal dinner calls for a neat bow under my shirt collar"
  "scarf":
    - "my neck is cold in this wind"
    - "it's snowing and I want to wrap up my neck and chin"
    - "I have a sore throat and want to keep my throat warm outside"
  "shawl":
    - "my shoulders are chilly in this sleeveless dress tonight"
    - "grandma feels cold and wants something draped around her shoulders"
  "gloves":
    - "my hands are cold while I wait for the bus"
    - "I need to keep my hands covered while I go out"
  "winter gloves":
    - "my fingers are numb from the freezing cold"
    - "we're building a snowman and my hands are frozen"
    - "it's minus five and I'm scraping the car"
  "gardening gloves":
    - "I'm pulling weeds and don't want dirt under my nails"
    - "I'm pruning the rose bushes and the thorns scratch my hands"
    - "I'm planting bulbs in the flower bed this afternoon"
  "rubber gloves":
    - "I'm scrubbing the toilet and don't want to touch the chemicals"
    - "the hot dishwater is drying out my hands"
    - "I need to clean out the greasy oven without ruining my skin"
  "work gloves":
    - "I'm moving rough planks and getting splinters in my palms"
    - "I'm hauling heavy bricks and my hands are getting cut up"
    - "my palms get blisters when I swing the axe all day"
  "oven mitt":
    - "the roast is ready and the tray is scorching hot"
    - "I need to take the hot casserole dish out of the oven"
    - "I burned my fingers grabbing the pan handle"
  "belt":
    - "my trousers keep slipping down my hips"
    - "these jeans are too loose at the waist"
  "suspenders":
    - "my trousers keep falling down and I don't want a waist strap"
    - "I want straps over my shoulders to hold up my trousers"
  "hat":
    - "I want something on my head before going outside"
    - "my head is getting cold and I have no hood"
  "sun hat":
    - "the sun is beating down on my face at the beach"
    - "I'm gardening at noon and want my face and neck shaded"
    - "the baby needs shade for her head while we're in the park"
  "rain hat":
    - "it's pouring and I need my head to stay dry while fishing"
    - "the rain is dripping down my neck while I walk"
  "beanie":
    - "my ears and head are freezing in this winter wind"
    - "it's snowing and I want a warm knitted thing on my head"
    - "I'm going skiing and my head gets cold"
  "baseball cap":
    - "the sun is in my eyes while I watch the game"
    - "I'm having a bad hair day and want to cover it casually"
    - "I need to shade my eyes while jogging"
  "cowboy hat":
    - "we're going to a western themed party"
    - "I'm going to the rodeo and want to look the part"
  "top hat":
    - "I'm dressing up as a magician for the show"
    - "he wants a tall formal headpiece for the old fashioned ball"
  "helmet":
    - "I need to protect my head in case I fall"
    - "I'm riding my motorbike to work"
  "bike helmet":
    - "I'm cycling to work through traffic"
    - "my son is learning to ride his bicycle today"
    - "we're going mountain biking on the trails"
  "hard hat":
    - "I'm walking onto the construction site"
    - "things might fall from the scaffolding above"
  "ski goggles":
    - "the snow glare on the slopes is blinding me"
    - "I'm skiing and the snow keeps blowing in my eyes"
  "swimming goggles":
    - "the chlorine in the pool stings my eyes"
    - "I want to see clearly underwater while doing laps"
  "safety goggles":
    - "I'm about to grind metal and sparks will fly"
    - "wood chips might fly into my eyes while I use the saw"
    - "I'm mixing strong chemicals in the lab"
  "earmuffs":
    - "the noise from the jackhammer is deafening"
    - "my ears are freezing in the winter wind"
    - "I'm using the loud chainsaw all afternoon"
  "ear plugs":
    - "my partner snores and I can't sleep"
    - "the neighbours are partying loudly and I need to sleep"
    - "I'm going to a loud rock concert tonight"
  "face mask":
    - "I have a cold and don't want to spread germs to others"
    - "the clinic requires us to cover our mouth and nose"
    - "there's a flu going around and I'm taking the crowded train"
  "dust mask":
    - "I'm sanding the walls and the air is full of dust"
    - "I'm cleaning out the dusty attic and keep coughing"
    - "I'm sweeping sawdust in the workshop and don't want to breathe it"
  "hairband":
    - "my hair keeps falling in my face while I work out"
    - "I want to keep my fringe back while washing my face"
  "hair tie":
    - "I want to put my hair up in a ponytail"
    - "my long hair keeps getting in the way while I cook"
    - "my daughter wants her hair in a braid for school"
  "shoes":
    - "I'm heading out and need something on my feet"
    - "the pavement is rough and I'm barefoot"
    - "my son needs to put something on his feet before school"
  "rain boots":
    - "the garden is all mud and puddles after the storm"
    - "the kids want to splash in the puddles outside"
    - "I have to walk across the flooded field without wet feet"
  "snow boots":
    - "there is deep snow outside and my feet will get wet and cold"
    - "we're going sledding and the snow is knee-deep"
    - "I need to shovel the driveway after the blizzard"
  "hiking boots":
    - "we're walking a rocky mountain trail tomorrow"
    - "I need ankle support for a long trek in the hills"
    - "the forest path is rough and muddy and I'm going for a hike"
  "work boots":
    - "I'm working on the building site and heavy things could drop on my toes"
    - "I need sturdy protective footwear for the warehouse shift"
  "boots":
    - "I need sturdy footwear that covers my ankles for the walk"
    - "it's autumn and I want something tougher than sneakers on my feet"
  "dress shoes":
    - "I'm wearing my suit tonight and need polished footwear to match"
    - "I have a formal dinner and my sneakers won't do"
    - "the wedding dress code needs smart polished footwear"
  "high heels":
    - "I want to look taller and elegant at the cocktail party"
    - "she's wearing an evening gown and needs elegant footwear"
  "sneakers":
    - "I want comfortable casual footwear for walking around town"
    - "the kids are going to play in the park after school"
    - "I'm going to a casual lunch and want comfy footwear"
  "running shoes":
    - "I'm going for a morning run in the park"
    - "I'm training for a marathon and my feet need cushioning"
    - "I need cushioned footwear for my jog on the treadmill"
  "sandals":
    - "it's hot and I want my feet to stay cool"
    - "we're going sightseeing on a hot summer day"
    - "my toes need to breathe in this heat"
  "flip flops":
    - "we're going to the beach and I'll walk on hot sand"
    - "I don't want to walk barefoot in the pool showers"
    - "I need something to slip on quickly to go to the pool"
  "slippers":
    - "my feet are cold on the tiled floor at home"
    - "I want something soft and cosy for my feet indoors"
    - "grandpa's bare feet are freezing in the living room"
  "loafers":
    - "I want smart footwear without laces to slip on"
    - "I need smart casual footwear for the office"
  "ballet flats":
    - "my feet hurt in heels and I want something flat and pretty"
    - "she needs light flat footwear for a long day in the city"
  "ice skates":
    - "the lake has frozen over and we want to glide on it"
    - "we're going to the ice rink this weekend"
  "roller skates":
    - "I want to roll around the park on wheels strapped to my feet"
    - "we're going to the roller disco tonight"
  "cleats":
    - "I'm playing soccer on the grass pitch and keep slipping"
    - "my son has rugby practice on a muddy field"
  "umbrella":
    - "it's pouring outside and I have to walk to the station"
    - "I don't want to get soaked on the way to the car"
    - "it's starting to rain and I have my good clothes on"
  "sunglasses":
    - "the sun is so bright I'm squinting"
    - "the glare off the water is hurting my eyes"
    - "I'm driving into the setting sun and can't see"
  "eyeglasses":
    - "everything looks blurry and I can't see clearly"
    - "I'm short-sighted and can't read the signs far away"
    - "I can't see the television clearly from the sofa"
  "reading glasses":
    - "the print in this book is too small for my eyes"
    - "I can't read the tiny label on the medicine bottle"
    - "grandpa has to hold the newspaper at arm's length to read it"
  "contact lens case":
    - "I need somewhere to soak my lenses overnight"
    - "I'm taking out my lenses before bed"
  "watch":
    - "I need to know the time without taking out my phone"
    - "I keep losing track of time during meetings"
    - "I want something on my wrist that tells the time"
  "wallet":
    - "I need to carry my cash and cards when I go out"
    - "I'm going to the shops and need my money"
    - "I need to pay the delivery man in cash"
  "purse":
    - "she needs a small bag for her money and lipstick"
    - "I want a little bag to carry coins and cards"
  "handbag":
    - "I need to carry my phone, keys and makeup with me"
    - "she's going out and needs a stylish bag for her things"
  "backpack":
    - "my son needs to carry his books to school"
    - "I'm going on a day hike and need to carry snacks and water"
    - "I want to keep my hands free while carrying my laptop"
  "briefcase":
    - "I need to carry important documents to the meeting"
    - "I'm heading to the office with my contracts and papers"
  "suitcase":
    - "I'm packing clothes for a week's holiday abroad"
    - "we're flying to visit my parents next week"
    - "I need to pack for my business trip"
  "duffel bag":
    - "I'm going to the gym and need to carry my kit"
    - "I need a big soft bag for my clothes for a weekend away"
  "tote bag":
    - "I'm going to the market and need something to carry my things"
    - "I want a simple open bag to carry my books to the library"
  "shopping bag":
    - "I'm going to the supermarket to buy groceries"
    - "the shop charges for bags so I want to bring my own"
    - "I need to carry all these groceries home"
  "beach bag":
    - "we're going to the beach and need to carry towels and sunscreen"
    - "I need something to carry swim stuff to the seaside"
  "fanny pack":
    - "I want my phone and cash strapped around my waist at the festival"
    - "I'm going jogging and want to carry my keys hands-free"
  "keys":
    - "I need to lock the front door on my way out"
    - "I'm locked out of the house"
    - "I need to unlock the shed"
  "car keys":
    - "I'm about to drive to work"
    - "I need to start the car and go to the shops"
    - "I need to unlock the car to get my bag out"
  "keychain":
    - "my keys are all loose and I keep losing them"
    - "I want to keep my house and car keys together on a loop"
  "passport":
    - "I'm flying to another country tomorrow morning"
    - "I need to show my identity at the border"
    - "we're checking in for our international flight"
  "id card":
    - "the security guard wants to know who I am"
    - "I have to prove my age to buy wine"
    - "I need to show proof of identity at the bank"
  "credit card":
    - "I need to pay for dinner at the restaurant"
    - "I want to buy something online"
    - "the shop doesn't take cash and I need to pay"
  "boarding pass":
    - "I'm about to get on my flight at the gate"
    - "the airline staff need to see my document to let me on the plane"
  "ticket":
    - "I need to get into the concert tonight"
    - "the conductor is checking everyone on the train"
    - "we're going to the cinema and I booked our seats"
  "phone":
    - "I need to call my mother"
    - "I want to send a text message to my friend"
    - "I have to ring the doctor to make an appointment"
  "phone charger":
    - "my phone battery is almost dead"
    - "my mobile is at two percent and I need to plug it in"
    - "I need to top up my phone overnight"
  "power bank":
    - "my phone is dying and there's no outlet on the train"
    - "I'm camping for days with no electricity and need to charge my phone"
  "earbuds":
    - "I want to listen to music on my jog without bothering anyone"
    - "I want to take a call privately on the bus"
  "headphones":
    - "I want to listen to music without disturbing my roommate"
    - "I have a video call and need to hear clearly"
    - "I want to block out the noise on the plane and enjoy a film"
  "smartwatch":
    - "I want to track my steps and heart rate on my wrist"
    - "I want to see my messages without pulling out my phone"
  "necklace":
    - "I want something pretty to wear around my neck tonight"
    - "this dress has a low neckline and needs some jewellery"
  "bracelet":
    - "I want some jewellery on my wrist for the party"
    - "my arm looks bare with this outfit"
  "ring":
    - "I'm proposing to my girlfriend tonight"
    - "I want some jewellery for my finger"
    - "we're exchanging vows at the wedding ceremony"
  "earrings":
    - "I want something sparkly for my pierced ears"
    - "she wants jewellery for her ears to match her necklace"
  "jewelry box":
    - "my necklaces are all tangled in the drawer"
    - "I need somewhere safe to keep my rings and bracelets"
  "cufflinks":
    - "my formal shirt has French cuffs with no buttons"
    - "I need to fasten the cuffs of my dress shirt for the wedding"
  "handkerchief":
    - "I have a runny nose and want to wipe it politely"
    - "I'm sweating and need to dab my forehead"
    - "she's crying at the wedding and needs to dry her tears"
  "lanyard":
    - "I need to hang my security pass around my neck"
    - "I keep losing my keys and want them around my neck"
  "name tag":
    - "everyone at the conference needs to know who I am"
    - "we're hosting a networking event and guests don't know each other's names"
  "badge":
    - "I need to show I'm staff to get into the building"
    - "security wants to see my access pass at the entrance"
  "toothbrush":
    - "I need to brush my teeth before bed"
    - "I just ate garlic and want to clean my teeth"
    - "the kids need to scrub their teeth in the morning"
  "toothpaste":
    - "I'm about to brush my teeth and need the minty paste"
    - "my son's bristles are dry and he needs something to put on them"
  "dental floss":
    - "there's a bit of spinach stuck between my teeth"
    - "the dentist told me to clean between my teeth every night"
    - "a popcorn husk is wedged between my molars"
  "mouthwash":
    - "my breath smells bad before the meeting"
    - "I want to rinse my mouth and freshen my breath"
  "soap":
    - "my hands are dirty and I need to wash them"
    - "I want to lather up and wash myself in the bath"
    - "the kids have sticky hands after eating sweets"
  "hand soap":
    - "I need to wash my hands at the bathroom basin"
    - "the guests want to clean their hands before dinner"
  "body wash":
    - "I'm taking a shower and need something to lather my body"
    - "I want to clean off after the gym in the shower"
  "shampoo":
    - "my hair is greasy and needs a wash"
    - "I'm in the shower and need to wash my hair"
    - "the baby has food in her hair after dinner"
  "conditioner":
    - "my hair is tangled and frizzy after washing"
    - "my hair feels dry and rough after shampooing"
  "towel":
    - "I'm soaking wet and need to dry off"
    - "I just washed my face and it's dripping"
    - "the dog came in from the rain and is all wet"
  "bath towel":
    - "I'm getting out of the bath and I'm dripping wet"
    - "I just finished my shower and need to dry my body"
  "hand towel":
    - "I just washed my hands and need to dry them"
    - "my hands are wet after washing up by the basin"
  "beach towel":
    - "we're going to the beach and need something to lie on the sand"
    - "the kids are coming out of the sea and need to dry off"
    - "I want to sunbathe by the pool"
  "washcloth":
    - "I want to wipe my face with warm water"
    - "I'm giving the baby a gentle wash in the bath"
  "sponge":
    - "there's a sticky mess on the counter that needs scrubbing"
    - "I need to soak up the water spilled on the table"
    - "the pan is crusty and needs a scrub"
  "loofah":
    - "my skin is rough and I want to exfoliate in the shower"
    - "I want to scrub dead skin off my back"
  "razor":
    - "I need to shave my stubble before work"
    - "I want to shave my legs before the beach"
  "electric razor":
    - "I want to shave quickly without foam or water"
    - "I want to trim my beard dry while traveling"
  "shaving cream":
    - "I'm about to shave and need a lather so the blade glides"
    - "my skin gets razor burn when I shave dry"
  "aftershave":
    - "my skin stings after I shaved this morning"
    - "I want my face to feel fresh and smell nice after shaving"
  "deodorant":
    - "I'm sweating and my armpits smell"
    - "I just came from the gym and don't want to smell"
    - "I want to stay fresh all day at the office"
  "perfume":
    - "I want to smell nice for my date tonight"
    - "she wants a lovely scent before going out"
  "lotion":
    - "my skin is dry and itchy after the shower"
    - "my hands are cracked from the cold weather"
    - "my legs feel rough and flaky"
  "sunscreen":
    - "we're spending all day in the sun at the beach"
    - "I don't want the kids to get sunburned"
    - "I'm going for a long hike in strong sunshine"
  "lip balm":
    - "my lips are dry and cracked"
    - "the wind has chapped my lips"
  "hairbrush":
    - "my hair is all tangled after waking up"
    - "I need to brush my daughter's long hair"
    - "my hair is a mess and I need to untangle it"
  "comb":
    - "I want to neatly part my hair"
    - "my hair needs to be tidied before the photo"
    - "I want to smooth my beard and hair before the meeting"
  "hair dryer":
    - "my hair is wet and I have to go out soon"
    - "I just washed my hair and it's cold outside"
    - "my daughter's hair is soaking after her bath"
  "hair straightener":
    - "my hair is curly and I want it sleek and straight"
    - "my frizzy hair needs to be flattened for the party"
  "curling iron":
    - "I want bouncy curls for the wedding"
    - "my hair is straight and I want waves"
  "hair clippers":
    - "my son needs a haircut and the barber is closed"
    - "I want to buzz my hair short"
  "nail clippers":
    - "my fingernails are too long and keep breaking"
    - "the baby's nails are scratching her face"
    - "my toenails need trimming before I wear sandals"
  "tweezers":
    - "a splinter of wood is stuck in my finger"
    - "I want to pluck a few stray eyebrow hairs"
    - "this tiny screw is too small to pick up with my fingers"
  "nail file":
    - "I broke a nail and the edge is jagged"
    - "I want to shape and smooth my fingernails"
  "cotton swabs":
    - "I want to clean my ears gently"
    - "I need to dab ointment on a tiny spot"
    - "I smudged my eyeliner and need to fix it precisely"
  "cotton balls":
    - "I want to remove my nail polish"
    - "I need to dab antiseptic on the scrape"
    - "I want to take off my makeup before bed"
  "makeup bag":
    - "I want to carry my lipstick and powder in my handbag"
    - "I need to pack my cosmetics for the trip"
  "lipstick":
    - "I want to add some colour to my lips for the party"
    - "my lips look pale and I'm going out tonight"
  "mirror":
    - "I want to see how I look before going out"
    - "I need to check my hair and outfit"
    - "I want to see my reflection while putting on makeup"
  "hand mirror":
    - "I need to check my makeup up close while sitting"
    - "I want to see the back of my haircut"
  "toilet paper":
    - "we ran out in the bathroom"
    - "I'm on the toilet and there's nothing to wipe with"
  "tissues":
    - "I have a runny nose and need to blow it"
    - "she's crying and needs to wipe her tears"
    - "I have a cold and keep sneezing"
  "wet wipes":
    - "the baby's face is covered in food"
    - "I have sticky hands and no sink nearby"
    - "I need to change the baby's nappy"
  "hand sanitizer":
    - "I want to disinfect my hands but there's no sink"
    - "I touched the handrail on the bus and want clean hands"
    - "we're about to eat a picnic and can't wash our hands"
  "bathroom scale":
    - "I want to know how much I weigh this morning"
    - "I'm on a diet and want to check if I lost weight"
  "shower curtain":
    - "water splashes all over the floor when I shower"
    - "I want privacy and to keep the water inside while showering"
  "bath mat":
    - "the bathroom floor is slippery when I get out of the bath"
    - "my wet feet are dripping on the tiles"
  "plunger":
    - "the toilet is clogged and won't flush"
    - "the sink drain is blocked and water won't go down"
  "toilet brush":
    - "the inside of the toilet bowl is dirty"
    - "I need to scrub the toilet"
  "first aid kit":
    - "my son fell off his bike and scraped his knee badly"
    - "someone cut their hand at the picnic and we need to treat it"
    - "I burned my arm on the stove and need to patch it up"
  "bandage":
    - "I cut my finger while chopping onions and it's bleeding"
    - "my daughter grazed her knee and needs it covered"
    - "I twisted my ankle and want to wrap it for support"
  "gauze":
    - "the wound is bleeding a lot and needs a soft dressing"
    - "I need to pad and dress this deep cut"
  "medical tape":
    - "the dressing on my wound keeps falling off"
    - "I need to hold the gauze pad in place on his arm"
  "antiseptic":
    - "I scraped my knee on the gravel and want to clean the wound"
    - "this cut might get infected if I don't disinfect it"
  "thermometer":
    - "my child feels hot and I think she has a fever"
    - "I feel feverish and want to check my temperature"
    - "the baby is flushed and I'm worried she's running a temperature"
  "medicine":
    - "I have a terrible headache and need something for it"
    - "my back hurts and I need something for the pain"
    - "I feel sick with the flu and need some relief"
  "pill bottle":
    - "I need to take my prescribed tablets with breakfast"
    - "where is the container with my prescription from the pharmacy"
  "cough syrup":
    - "I can't stop coughing and my throat is sore"
    - "my son has a tickly cough that keeps him awake at night"
  "ice pack":
    - "I bumped my head and there's a bump swelling up"
    - "I twisted my ankle and it's swelling"
    - "my knee is bruised after the football match"
  "heating pad":
    - "my lower back muscles are stiff and sore"
    - "I have period cramps and want warmth on my belly"
    - "my neck is aching and warmth would help it relax"
  "crutches":
    - "I broke my leg and can't put weight on my foot"
    - "I sprained my ankle and need help walking"
  "wheelchair":
    - "grandma can't walk and needs to get around the house"
    - "the patient is unable to walk to the car"
  "walking cane":
    - "grandpa is unsteady on his feet and needs something to lean on"
    - "my knee is weak and I need support while I walk"
  "blood pressure monitor":
    - "the doctor told me to check my blood pressure every day"
    - "I feel dizzy and want to measure my blood pressure"
  "inhaler":
    - "I'm having an asthma attack and can't breathe"
    - "my chest is tight and I'm wheezing"
  "eye drops":
    - "my eyes are dry and itchy"
    - "my eyes are red and irritated from staring at the screen"
  "face shield":
    - "I'm grinding metal and sparks could hit my face"
    - "I need to protect my whole face from chemical splashes"
  "fire extinguisher":
    - "the pan on the stove has caught fire"
    - "there are flames coming from the rubbish bin"
    - "the engine of the car is on fire"
  "fire blanket":
    - "the oil in the frying pan is on fire"
    - "a small fire started on the stove and I want to smother it"
  "smoke detector":
    - "I want to be warned if smoke fills the house at night"
    - "we need something on the ceiling to detect smoke from a fire"
  "fire alarm":
    - "I need to warn everyone in the building to evacuate"
    - "there's a fire and everyone in the office must be alerted"
  "carbon monoxide detector":
    - "I worry about poisonous gas leaking from our old boiler"
    - "we have a gas heater and want to be warned of odourless fumes"
  "emergency kit":
    - "we need to be prepared for a hurricane or earthquake"
    - "the power is out and we might have to evacuate"
    - "I want supplies ready in case of a disaster"
  "whistle":
    - "I'm lost in the woods and need to signal for help"
    - "I'm refereeing the kids' football game"
    - "I need to get the attention of the class on the playground"
  "flashlight":
    - "the power went out and it's pitch dark"
    - "I dropped my keys under the car and can't see them"
    - "I need to check the dark basement"
  "headlamp":
    - "I'm fixing the car at night and need both hands free to see"
    - "we're hiking after sunset and I want light on my head"
    - "I need light while setting up the tent in the dark"
  "lantern":
    - "we're camping and need light around the campsite"
    - "I want a light to hang in the tent at night"
  "candle":
    - "I want a cosy romantic atmosphere for dinner"
    - "the power is out and we need some soft light"
    - "the birthday cake needs something to blow out while we sing"
  "matches":
    - "I need to light the campfire"
    - "I want to light a candle on the table"
    - "the gas stove needs to be lit by hand"
  "lighter":
    - "I need to light the barbecue"
    - "I want to light a candle quickly"
    - "the fire in the fireplace needs to be started"
  "batteries":
    - "the remote control stopped working because its power ran out"
    - "my wireless mouse died and needs fresh power cells"
    - "my son's toy car ran out of power"
  "life jacket":
    - "we're going out on the boat and I can't swim well"
    - "the kids are going kayaking on the lake"
    - "I'm worried about falling overboard and can't stay afloat"
  "safety vest":
    - "I'm working near the road and drivers need to see me"
    - "I'm cycling at night and want to be visible to traffic"
    - "I have to walk along the highway after my car broke down"
  "refrigerator":
    - "the milk needs to stay cold and fresh"
    - "I want to keep the leftovers from going bad"
    - "I want a cold drink from the kitchen"
  "freezer":
    - "I want to keep this meat frozen for next month"
    - "the ice cream is melting and needs to stay frozen"
    - "I need ice cubes for the drinks"
  "stove":
    - "I need to boil the pasta water on the hob"
    - "I need a hot burner to cook dinner in a pan"
    - "the soup needs to simmer on a burner"
  "oven":
    - "I want to bake a cake for the party"
    - "the chicken needs to roast for an hour"
    - "I'm baking a loaf of bread this afternoon"
  "microwave":
    - "I want to heat up my leftovers quickly"
    - "my coffee has gone cold and I want to reheat it"
    - "I need to defrost the mince fast"
  "toaster":
    - "I want crispy toasted bread for breakfast"
    - "I'd like two slices of toast with butter"
  "toaster oven":
    - "I want to reheat one slice of pizza without heating the big oven"
    - "I want to bake a small portion and toast some bagels"
  "kettle":
    - "I want to boil water for a cup of tea"
    - "I need hot water for my instant noodles"
    - "our guests would like some tea"
  "coffee maker":
    - "I need my morning coffee to wake up"
    - "the guests would like freshly brewed coffee after dinner"
    - "I'm so tired and want an espresso"
  "blender":
    - "I want to make a fruit smoothie"
    - "I want to purée this soup until smooth"
    - "I'm making a milkshake for the kids"
  "food processor":
    - "I need to chop a huge pile of vegetables quickly"
    - "I want to make hummus from chickpeas"
    - "I need to shred lots of cabbage for coleslaw"
  "mixer":
    - "I need to beat the cake batter until fluffy"
    - "I want to knead bread dough without doing it by hand"
  "juicer":
    - "I want fresh orange juice this morning"
    - "I want to squeeze juice from these carrots and apples"
  "rice cooker":
    - "I want perfectly cooked rice without watching the pot"
    - "we're having curry and need fluffy rice"
  "slow cooker":
    - "I want a stew to cook all day while I'm at work"
    - "I want to cook beef slowly for eight hours"
  "pressure cooker":
    - "I need to cook these dried beans fast"
    - "the tough beef needs to be tender in half an hour"
  "air fryer":
    - "I want crispy fries without deep frying in oil"
    - "I want to crisp up chicken wings with less fat"
  "dishwasher":
    - "there's a pile of dirty dishes after the dinner party"
    - "I don't want to wash all these plates by hand"
  "sink":
    - "I need running water to wash my hands"
    - "the dirty pots need to be washed up"
    - "I want to rinse these vegetables under the tap"
  "frying pan":
    - "I want to fry some eggs for breakfast"
    - "I'm making pancakes for the kids this morning"
    - "I need to sear the steak"
  "saucepan":
    - "I need to boil some eggs"
    - "I'm heating up soup on the stove"
    - "the pasta needs a pan of boiling water"
  "stock pot":
    - "I'm making a huge batch of soup for the whole family"
    - "I want to simmer chicken bones for broth"
  "wok":
    - "I'm making a stir fry with noodles and vegetables"
    - "I want to cook quickly over high heat Chinese style"
  "baking tray":
    - "I'm baking a batch of cookies"
    - "I want to roast these vegetables flat in the oven"
  "cake tin":
    - "I'm baking a birthday sponge for my daughter"
    - "the cake batter is ready to go into the oven"
  "muffin tin":
    - "I'm baking a dozen cupcakes for the school fair"
    - "I want to bake muffins for breakfast"
  "loaf pan":
    - "I'm baking banana bread in a rectangular mould"
    - "I want to bake a loaf of homemade bread"
  "casserole dish":
    - "I'm making lasagne to bake in the oven"
    - "I want to bake a potato gratin and serve it at the table"
  "roasting pan":
    - "I'm roasting a turkey for Thanksgiving"
    - "the Sunday roast chicken needs to go in the oven"
  "mixing bowl":
    - "I need to combine flour, eggs and sugar for the batter"
    - "I'm tossing a big salad with dressing"
  "bowl":
    - "I want to eat some cereal with milk"
    - "I need something to serve the soup in"
    - "I want some ice cream for dessert"
  "plate":
    - "I need something to put my sandwich on"
    - "dinner is ready and needs to be served"
    - "we're setting the table for four"
  "cup":
    - "I'd like a drink of water"
    - "the child wants something to drink her juice from"
  "mug":
    - "I want a big hot coffee to warm my hands"
    - "I'd like a big hot chocolate on this cold evening"
    - "I want my morning tea in something with a handle"
  "teacup":
    - "grandma wants her afternoon tea served properly"
    - "we're having a fancy high tea with the neighbours"
  "saucer":
    - "I need something under the teacup to catch drips"
    - "I want to serve tea to the guests the proper way"
  "glass":
    - "I'm thirsty and want some water"
    - "I'd like to pour myself some orange juice"
    - "the guests would like something cold to drink"
  "wine glass":
    - "I want to pour some red wine with dinner"
    - "we're opening a nice bottle of wine"
  "champagne flute":
    - "we're toasting the newlyweds with bubbly"
    - "we're celebrating New Year with sparkling wine"
  "beer mug":
    - "I want to pour a cold lager"
    - "we're watching the match and drinking beer"
  "water bottle":
    - "I'm going for a long hike and need to carry water"
    - "I need to stay hydrated at the gym"
    - "my son needs water for school"
  "thermos":
    - "I want to keep my coffee hot during the long drive"
    - "I'm going ice fishing and want hot soup for hours"
    - "I need cold drinks to stay cold on the hot day out"
  "teapot":
    - "I want to brew a pot of tea for the guests"
    - "we're having afternoon tea for four people"
  "jug":
    - "I need to pour milk for everyone's cereal"
    - "I want to serve water for the whole table"
    - "I need to water the houseplants"
  "carafe":
    - "I want to serve house wine at the dinner table"
    - "I need to put water on the table for the guests"
  "fork":
    - "I need something to eat my pasta with"
    - "I'm eating salad and need to spear the lettuce"
  "knife":
    - "I need to cut my steak"
    - "I want to butter my toast"
    - "I need to slice this apple"
  "spoon":
    - "I want to eat my soup"
    - "I need to stir my coffee"
    - "the baby needs to be fed her yoghurt"
  "teaspoon":
    - "I need to stir sugar into my tea"
    - "the recipe calls for a small measure of baking powder"
  "tablespoon":
    - "the recipe needs a large measure of honey"
    - "I need to serve the peas at the table"
  "chopsticks":
    - "we ordered sushi for dinner and want to eat it properly"
    - "I want to eat my ramen noodles Japanese style"
  "cutlery":
    - "we need to set the table for dinner"
    - "the guests need knives, forks and spoons"
  "chef's knife":
    - "I need to chop onions and carrots for the soup"
    - "I want to dice this chicken breast"
    - "I need to mince garlic and herbs"
  "bread knife":
    - "I need to slice this crusty loaf"
    - "I want to cut the baguette without squashing it"
  "paring knife":
    - "I need to peel and core these apples"
    - "I want to trim the strawberries"
  "cleaver":
    - "I need to chop through these chicken bones"
    - "I want to hack the pork ribs into pieces"
  "cutting board":
    - "I need a surface to chop vegetables on"
    - "I don't want to scratch the countertop while slicing"
  "spatula":
    - "I need to flip the pancakes"
    - "the burgers are ready to turn over"
    - "I need to scrape the batter from the bowl"
  "wooden spoon":
    - "I need to stir the risotto"
    - "the tomato sauce needs stirring so it doesn't stick"
  "whisk":
    - "I need to beat the eggs for an omelette"
    - "I want to whip the cream"
  "ladle":
    - "I need to serve soup into bowls"
    - "I want to scoop stew into everyone's dishes"
  "tongs":
    - "I need to turn the sausages on the grill"
    - "I want to serve salad without using my hands"
    - "I need to grab hot corn from the boiling water"
  "rolling pin":
    - "I need to roll out the pie dough"
    - "I'm making pizza base and need to flatten it"
  "grater":
    - "I want cheese on my pasta"
    - "I need to shred carrots for the salad"
    - "I want lemon zest for the cake"
  "peeler":
    - "I need to peel the potatoes"
    - "I need to skin the carrots"
    - "I want to take the skin off these apples"
  "colander":
    - "the pasta is cooked and needs draining"
    - "I want to rinse the berries"
  "sieve":
    - "I need to sift the flour for the cake"
    - "I want to strain the lumps out of the sauce"
  "can opener":
    - "I want to open a tin of beans"
    - "the cat food tin has no pull tab"
  "bottle opener":
    - "I want to open a cold beer"
    - "this soda bottle has a metal cap"
  "corkscrew":
    - "I want to open this bottle of wine"
    - "the cork is stuck in the wine bottle"
  "measuring cup":
    - "the recipe calls for two cups of flour"
    - "I need exactly 250 millilitres of milk"
  "measuring spoons":
    - "the recipe needs half a teaspoon of salt"
    - "I need to measure a small amount of vanilla"
  "kitchen scale":
    - "the recipe calls for 200 grams of sugar"
    - "I need to weigh the flour for bread"
  "timer":
    - "the cake needs to bake for exactly 40 minutes"
    - "I don't want to forget the eggs boiling"
    - "I want a countdown for my workout"
  "oven thermometer":
    - "I'm not sure the oven is really at the right temperature"
    - "my cakes keep burning and I think the oven runs hot"
  "salt shaker":
    - "the soup tastes bland and needs a little seasoning"
    - "I want to season my fries"
  "pepper grinder":
    - "I want freshly ground spice on my steak"
    - "I want to season my salad with black seasoning"
  "spice rack":
    - "I want to organise all the spices in the kitchen"
    - "I need to find the cumin and paprika"
  "oil bottle":
    - "I need to drizzle some oil into the pan"
    - "I'm dressing a salad and need something to drizzle"
  "sugar bowl":
    - "I want to sweeten my coffee"
    - "the guests want some sweetener for their tea"
  "napkin":
    - "I need to wipe my mouth"
    - "we're setting the table for guests"
  "tablecloth":
    - "I want to cover the dining table for the dinner party"
    - "the table is scratched and needs a covering"
  "placemat":
    - "I want to protect the table from hot plates"
    - "I'm setting the table and don't want stains on the wood"
  "coaster":
    - "I don't want my cold drink leaving rings on the table"
    - "my mug is leaving stains on the wooden coffee table"
  "tray":
    - "I want to carry drinks to the guests"
    - "I'm bringing breakfast in bed to my wife"
    - "I need to carry several plates at once"
  "lunch box":
    - "my son needs to take his sandwich to school"
    - "I want to pack my lunch for work"
  "food container":
    - "I want to save the leftovers for tomorrow"
    - "I need to store the soup in the fridge"
    - "I'm meal prepping for the week"
  "aluminum foil":
    - "I want to wrap the potatoes for the barbecue"
    - "I need to cover the turkey so it doesn't burn"
  "plastic wrap":
    - "I want to cover the salad bowl to keep it fresh"
    - "I need to wrap the sandwiches tight"
  "paper towels":
    - "I spilled juice on the counter"
    - "I need to wipe up the mess on the floor"
    - "I want to drain the bacon grease"
  "dish soap":
    - "the pans are greasy and need washing"
    - "I'm washing up the dishes by hand"
  "dish rack":
    - "I want the washed plates to drip dry"
    - "I just finished washing up and need somewhere to put the dishes"
  "dish towel":
    - "I need to dry the washed dishes"
    - "my wet hands need drying in the kitchen"
  "trash bag":
    - "the rubbish bin is full and needs a new liner"
    - "I need to collect all this rubbish after the party"
  "trash bin":
    - "I need to throw away this wrapper"
    - "where can I throw the rubbish"
  "recycling bin":
    - "I have empty bottles and cans to throw away"
    - "I want to get rid of this cardboard properly"
  "compost bin":
    - "I have vegetable peels and food scraps"
    - "I want to turn kitchen waste into garden soil"
  "bread":
    - "I want to make toast for breakfast this morning"
    - "I need two slices to make my son a sandwich"
    - "we need a fresh loaf from the bakery for dinner"
  "milk":
    - "my cereal is dry and needs something poured over it"
    - "I like a splash of something white in my coffee"
    - "the baby's bottle needs filling with something to drink"
  "eggs":
    - "I'm going to fry a couple for breakfast"
    - "the cake recipe calls for three of them, beaten"
    - "I feel like an omelette for lunch"
  "cheese":
    - "I'd like to grate some over my pasta"
    - "I want a slice of cheddar in my sandwich"
    - "we're putting together a platter with crackers for the guests"
  "butter":
    - "my toast needs something to spread on it"
    - "the recipe says to melt a knob of it in the pan"
    - "I want to spread something creamy on this warm roll"
  "flour":
    - "I want to bake a loaf of bread from scratch"
    - "the pancake batter recipe needs two cups of a white powder"
    - "I need to dust the counter before rolling out the dough"
  "sugar":
    - "my coffee is too bitter, I like it sweeter"
    - "the cookie recipe needs a cup of something sweet"
    - "I want to sweeten my tea with a spoonful"
  "coffee":
    - "I'm so sleepy, I need a hot drink to wake up"
    - "I can't start my morning without my usual cup of espresso"
    - "our guests would like a hot cup of joe after dinner"
  "tea":
    - "I'd love a hot cup of Earl Grey with milk"
    - "I want to brew a pot of something warm for the afternoon"
    - "my grandmother would like a cuppa with her biscuits"
  "water":
    - "I'm really thirsty after my run"
    - "I need to take my pills and have nothing to drink"
    - "I feel dehydrated and want something plain to drink"
  "juice":
    - "I'd like a glass of something fruity with my breakfast"
    - "the kids want something sweet and fruity to drink"
    - "I fancy a fresh glass of apple or orange"
  "soda":
    - "I'm craving something fizzy and sweet to drink"
    - "the kids want a can of cola with their pizza"
    - "I'd like a cold fizzy drink, something like lemonade"
  "wine bottle":
    - "we're having guests for dinner and want a red to go with it"
    - "I need something nice to bring to the dinner party"
    - "I'd like to pour a glass of merlot to relax"
  "beer":
    - "I'd like a cold lager while watching the match"
    - "my friends are coming over for a barbecue and want a pint"
    - "I fancy a cold pale ale after work"
  "champagne":
    - "we want to make a toast to celebrate the engagement"
    - "it's New Year's Eve and we need bubbly for midnight"
    - "we're celebrating a promotion and want to pop a cork"
  "cereal":
    - "I want a quick bowl of cornflakes for breakfast"
    - "the kids want something crunchy with milk before school"
    - "I'm hungry and want a bowl of muesli"
  "rice":
    - "I want to make a risotto for dinner tonight"
    - "the curry needs a grain to serve it on"
    - "I'm making sushi and need the sticky white grains"
  "pasta":
    - "I want to cook spaghetti with tomato sauce for dinner"
    - "I need something quick to boil for the kids' dinner"
    - "I'm making lasagne and need the noodles for it"
  "soup":
    - "I have a cold and want something warm and brothy"
    - "it's freezing out and I want a hot bowl of something"
    - "my sick mother could only manage some chicken broth"
  "apple":
    - "I want a crunchy piece of fruit for a healthy snack"
    - "I'm baking a pie and need some fruit to slice"
    - "I want to put a piece of fruit in my son's lunch"
  "banana":
    - "I need a quick energy snack before my run"
    - "I want to mash a ripe yellow fruit into my smoothie"
    - "the baby needs a soft yellow fruit she can eat easily"
  "orange":
    - "I want to squeeze fresh citrus juice for breakfast"
    - "I feel a cold coming on and want some vitamin C"
    - "I'd like a sweet citrus fruit I can peel for a snack"
  "lemon":
    - "this fish needs a squeeze of something sour"
    - "I want to make a sour homemade drink for the kids"
    - "my hot honey drink for my sore throat needs a sour citrus slice"
  "grapes":
    - "I want a bunch of small juicy fruit to snack on"
    - "the cheese platter needs some little green fruit alongside"
    - "my daughter likes small seedless fruit in her lunchbox"
  "strawberries":
    - "I want red berries to go with cream for dessert"
    - "the cake needs some fresh red berries on top"
    - "I want to dip some fruit in melted chocolate"
  "fruit bowl":
    - "the apples and bananas keep rolling around the counter"
    - "I want to display some oranges on the dining table"
    - "the guests might want to help themselves to a healthy snack"
  "vegetables":
    - "I want to make a stir fry with lots of greens"
    - "the doctor says I should eat more greens and roots"
    - "I'm making a salad and need some fresh produce"
  "tomato":
    - "I'm making a salad and need something red and juicy to slice"
    - "the pasta sauce needs a few ripe red ones"
    - "I want a slice of something red in my burger"
  "potato":
    - "I want to make mash to go with the sausages"
    - "I'm making chips and need something to cut into fries"
    - "I want to bake something starchy in its jacket for lunch"
  "onion":
    - "the stew needs something to fry first for flavour"
    - "I'm chopping something that makes my eyes water"
    - "the recipe says to dice one and fry it until golden"
  "carrot":
    - "the rabbit needs a crunchy orange vegetable"
    - "I want some orange sticks to dip in hummus"
    - "the stew needs an orange root vegetable chopped in"
  "cookies":
    - "I want something sweet and crunchy to dunk in my milk"
    - "the kids want a sweet biscuit after school"
    - "I'd like a chocolate chip treat with my coffee"
  "cake":
    - "we're celebrating and need a sweet dessert to slice"
    - "our guests are coming for afternoon coffee and want something sweet"
    - "I want a slice of sponge with my tea"
  "birthday cake":
    - "it's my daughter's birthday and we need to blow out candles"
    - "we're throwing a surprise party for my dad's sixtieth"
    - "we need something to sing happy birthday over"
  "cupcakes":
    - "the school bake sale wants small individual treats"
    - "I need little frosted treats for each child at the party"
    - "I want a small iced sponge just for myself"
  "chocolate":
    - "I'm craving something sweet and cocoa-flavoured"
    - "I want a small sweet gift to say thank you"
    - "I need to melt a bar of something dark for the cake"
  "candy":
    - "the kids want lollipops as a treat"
    - "trick-or-treaters will be knocking on the door tonight"
    - "I need something sugary to fill the party bags"
  "popcorn":
    - "we're watching a movie tonight and want a snack to munch"
    - "I want something salty and buttery for film night"
    - "the kids want a big bowl of kernels to munch during the film"
  "snacks":
    - "I'm peckish between meals and want a little something"
    - "the kids need something to munch on the car trip"
    - "friends are coming to watch the game and will want nibbles"
  "sandwich":
    - "I need a quick lunch I can eat at my desk"
    - "pack my son something to eat at school today"
    - "I'm hungry but don't have time to cook a meal"
  "pizza":
    - "it's Friday night and we want something cheesy and easy"
    - "the kids want a takeaway with pepperoni and mozzarella"
    - "I don't want to cook tonight, let's order a large margherita"
  "ice cream":
    - "it's a hot day and I want a cold sweet dessert"
    - "the kids want a scoop of vanilla in a cone"
    - "I want something frozen to go with the apple pie"
  "honey":
    - "my sore throat needs something sweet stirred into warm lemon"
    - "I'd like something golden and sticky on my toast"
    - "I want to sweeten my porridge naturally"
  "jam":
    - "I want a sweet strawberry spread on my scones"
    - "my toast needs something fruity spread on it"
    - "I'm making a peanut butter and fruit spread sandwich"
  "ketchup":
    - "my fries need a red sauce to dip in"
    - "the kids want tomato sauce on their burgers"
    - "this hot dog needs a squirt of red sauce"
  "baby food":
    - "the baby is hungry and needs her puree"
    - "my six-month-old is starting on solids today"
    - "I need a jar of mashed carrot for the infant"
  "pet food":
    - "the dog is hungry and his bowl is empty"
    - "the cat is meowing at me, it's her dinner time"
    - "it's time to feed the hamster"
  "chair":
    - "I need somewhere to sit down at the table"
    - "an extra guest arrived and has nowhere to sit"
    - "my legs are tired, I want to sit for a minute"
  "armchair":
    - "I want to sink into something cosy and read by the fire"
    - "grandpa wants a padded seat with arms to relax in"
    - "I'd like a soft upholstered seat to curl up in with a book"
  "office chair":
    - "I sit at my computer all day and my back hurts"
    - "I need a swivel seat with wheels for my study"
    - "my new home office has nowhere to sit at the desk"
  "folding chair":
    - "we need extra seats for the garden party that pack away after"
    - "I'm going to watch the outdoor concert and want to sit"
    - "we're short of seats and have little storage space"
  "rocking chair":
    - "I want to gently rock the baby to sleep while I sit"
    - "grandma loves swaying back and forth on the porch"
    - "I'd like to sway gently while knitting by the fire"
  "stool":
    - "I need a simple seat without a back at the workbench"
    - "I want a small backless seat to perch on while I milk the goat"
    - "the piano needs a little seat to sit on"
  "bar stool":
    - "I want to sit at the kitchen counter for breakfast"
    - "the breakfast bar is too high for normal seats"
    - "guests want to perch at the home bar with their drinks"
  "step stool":
    - "I can't reach the top shelf in the kitchen"
    - "my toddler can't reach the sink to wash her hands"
    - "the jar on top of the cupboard is just out of reach"
  "bench":
    - "we need a long seat for several kids at the picnic"
    - "I want somewhere to sit in the hallway and put my shoes on"
    - "the garden needs a seat for two or three people"
  "sofa":
    - "I want to stretch out in the living room and watch TV"
    - "my friend is staying over and needs somewhere to crash"
    - "the whole family wants to sit together for movie night"
  "loveseat":
    - "the small living room only has space for a two-seater"
    - "my partner and I want to cuddle up on a small settee for two"
    - "I need a compact seat for two in the reading nook"
  "recliner":
    - "I want to lean back with my feet up and watch the game"
    - "after surgery grandpa needs a seat that tilts back"
    - "I'd like to lie back and nap in the living room"
  "ottoman":
    - "my feet ache and I want to prop them up"
    - "I need somewhere low to rest my legs while I read"
    - "a low padded seat with storage inside would be handy"
  "bean bag":
    - "the kids want to flop onto something squishy for gaming"
    - "I want a soft floppy seat for the teenager's room"
    - "I'd like to lounge on the floor on something squishy"
  "table":
    - "I need a flat surface to put these dishes on"
    - "we need somewhere to eat our meal together"
    - "I want somewhere to lay out the jigsaw puzzle"
  "dining table":
    - "we're hosting a dinner for eight tonight"
    - "the family wants to sit down together for Sunday lunch"
    - "I need somewhere to serve the roast to everyone"
  "coffee table":
    - "I want somewhere low in front of the sofa for my drink"
    - "the magazines and remote need a place near the couch"
    - "guests need somewhere to put their mugs in the living room"
  "side table":
    - "I need a small surface beside the armchair for my drink"
    - "there's nowhere next to the couch to put my lamp"
    - "I want a little stand next to the sofa for my book"
  "bedside table":
    - "I need somewhere next to my bed for my glasses at night"
    - "I want my phone and alarm within reach while I sleep"
    - "there's nowhere to put my water glass beside the bed"
  "desk":
    - "I need somewhere to work on my laptop"
    - "my son needs a place to do his homework"
    - "I want to set up a study corner with my computer"
  "standing desk":
    - "sitting all day is hurting my back, I want to work upright"
    - "my doctor says I should stand more while I work"
    - "I want to type on my laptop on my feet"
  "bed":
    - "I'm exhausted and want to lie down and sleep"
    - "the guest room needs somewhere for visitors to sleep"
    - "my daughter is sick and should rest lying down"
  "double bed":
    - "my partner and I need somewhere to sleep together"
    - "the guest room should sleep a couple comfortably"
    - "a single is too small for both of us"
  "bunk bed":
    - "my two boys share a small room and need places to sleep"
    - "we need to sleep two kids stacked one above the other"
    - "the kids' room is too small for two separate beds"
  "crib":
    - "the newborn needs a safe place to sleep with rails"
    - "our baby is arriving next month and needs somewhere to sleep"
    - "the infant keeps rolling and needs barred sides at night"
  "mattress":
    - "the old one is lumpy and my back aches every morning"
    - "our guest can sleep on the floor if we put something soft down"
    - "the new bed frame arrived but has nothing to sleep on"
  "pillow":
    - "I need something soft to rest my head on at night"
    - "my neck hurts from sleeping flat"
    - "the guest bed needs something for their head"
  "cushion":
    - "this wooden seat is hard, I want something soft to sit on"
    - "my lower back needs support on the sofa"
    - "the couch looks bare and needs some soft decorative squares"
  "blanket":
    - "I'm cold sitting on the sofa watching TV"
    - "grandma feels chilly in her armchair"
    - "I want something warm to wrap around me on the porch"
  "duvet":
    - "it's winter and I'm freezing under just a sheet"
    - "the bed needs a thick warm cover for the cold nights"
    - "the guest bed needs a cosy cover for tonight"
  "bed sheets":
    - "I need to make the bed with fresh linen"
    - "the kid wet the bed and we must change the linen"
    - "the mattress is bare and needs covering before sleep"
  "sleeping bag":
    - "we're camping in a tent this weekend and need to sleep warm"
    - "my son is going to a sleepover on his friend's floor"
    - "I'll be sleeping outdoors under the stars tonight"
  "wardrobe":
    - "my dresses and coats need somewhere to hang"
    - "I have nowhere to put all my hanging clothes in the bedroom"
    - "my shirts will get creased unless I hang them up somewhere"
  "dresser":
    - "I need somewhere to keep my folded jumpers and socks"
    - "my baby's clothes need a place in the nursery"
    - "I want bedroom furniture to keep folded t-shirts and underwear"
  "cabinet":
    - "I want to store these things out of sight behind doors"
    - "the cleaning products should be kept behind a closed door"
    - "I need somewhere to hide away the clutter"
  "filing cabinet":
    - "my office paperwork needs to be organised into folders"
    - "I need somewhere to keep tax documents safely sorted"
    - "the invoices are piling up, they need proper storage"
  "bookshelf":
    - "my novels are stacked on the floor with nowhere to go"
    - "I want to organise my book collection in the study"
    - "these books need somewhere upright to stand"
  "shelf":
    - "I need somewhere on the wall to put these ornaments"
    - "there's no space to put the spice jars"
    - "I want a ledge above the desk for my books"
  "shoe rack":
    - "our shoes are piled up in a mess by the front door"
    - "I need somewhere to keep my trainers and boots tidy"
    - "guests take their shoes off and need a place for them"
  "coat rack":
    - "guests have arrived and need somewhere to hang their coats"
    - "our jackets are piled on the chair by the entrance"
    - "I want somewhere in the hallway to hang my coat"
  "hat stand":
    - "I want somewhere by the entrance to hang my hats"
    - "my caps and fedoras keep falling off the hook"
    - "we want a tall wooden pole with pegs for hats in the hall"
  "tv stand":
    - "the new television needs something to sit on"
    - "I want to put the screen and the game console somewhere"
    - "our telly is on the floor and needs raising"
  "display cabinet":
    - "I want to show off my porcelain collection behind glass"
    - "my trophies and ornaments should be on view but dust-free"
    - "the fine china needs a glass-fronted piece to be shown in"
  "sideboard":
    - "the dining room needs somewhere to keep the good plates"
    - "I want a long low piece to store table linen and serving dishes"
    - "we need somewhere to set out the buffet dishes by the table"
  "kitchen island":
    - "I want a central worktop to chop vegetables on"
    - "the guests can gather around the middle of the kitchen"
    - "I need more prep space in the centre of the kitchen"
  "counter":
    - "I need a work surface in the kitchen to knead dough"
    - "where can I put the groceries down in the kitchen"
    - "I want to chop onions on the kitchen worktop"
  "cupboard":
    - "the tins and cereal boxes need storing in the kitchen"
    - "I want to put the plates away behind a door"
    - "the hoover and mop need somewhere out of sight"
  "drawer":
    - "the cutlery needs somewhere to go in the kitchen"
    - "I want somewhere to keep my socks and small things"
    - "these batteries and pens need a place to be tucked away"
  "storage box":
    - "I need to pack away the winter clothes for summer"
    - "the Christmas decorations need somewhere to be kept"
    - "I want to store old photos and papers in the attic"
  "toy box":
    - "the kids' toys are scattered all over the floor"
    - "I want to tidy away the building blocks and dolls"
    - "my son needs somewhere to put his toys at bedtime"
  "chest":
    - "I want a big lidded box at the foot of the bed for blankets"
    - "the spare quilts need storing in a large wooden box"
    - "I need a sturdy box to pack things for moving"
  "crate":
    - "I need to carry these apples from the orchard"
    - "the bottles need a sturdy box to be moved in"
    - "I want a wooden box to stack vegetables in the shed"
  "hammock":
    - "I want to swing lazily between two trees in the garden"
    - "on holiday I want to nap outside in the shade"
    - "I'd like to lie swaying in the breeze on the porch"
  "high chair":
    - "the baby needs a raised seat to eat with us at the table"
    - "I need to feed my toddler her lunch at the table"
    - "our little one can't sit at adult height to eat"
  "changing table":
    - "the baby has a dirty nappy and needs changing"
    - "I need a safe flat surface to change the baby's diaper"
    - "my back hurts from changing the baby on the floor"
  "playpen":
    - "I need to keep the toddler safe while I cook"
    - "the baby crawls everywhere, I need an enclosed play space"
    - "somewhere fenced for my little one to play safely"
  "room divider":
    - "I want to split the studio into a sleeping area and living area"
    - "I need some privacy in the shared room"
    - "I want to screen off my work corner from the lounge"
  "lamp":
    - "it's getting dark in the living room"
    - "I can't see well in this dim corner"
    - "the room feels gloomy in the evening, I want some soft light"
  "desk lamp":
    - "I can't see my notes while working late at my desk"
    - "my son needs better light for his homework"
    - "I want a focused light for reading in bed at night"
  "floor lamp":
    - "the corner by the armchair needs a tall light"
    - "I want a standing light beside the sofa for reading"
    - "the living room has no ceiling light, I need tall lighting"
  "ceiling light":
    - "the whole room is dark, I need light from overhead"
    - "I want to light up the entire kitchen from above"
    - "it's too dark to find anything in this room"
  "light bulb":
    - "the lamp flickered and burned out"
    - "the kitchen light went pop and stopped working"
    - "the hallway light is dead, it needs a new one screwed in"
  "chandelier":
    - "I want an elegant crystal light hanging in the dining room"
    - "the grand entrance hall needs a fancy hanging light"
    - "we want a glamorous light fixture above the dinner table"
  "night light":
    - "my daughter is scared of the dark at bedtime"
    - "I need a dim glow so I don't trip going to the loo at night"
    - "the baby's room needs a soft glow for night feeds"
  "curtains":
    - "the morning sun wakes me up too early"
    - "the neighbours can see straight into our living room"
    - "I want to shut out the streetlight at night"
  "blinds":
    - "the sun is glaring on my computer screen"
    - "I want to adjust the slats to let in a little light"
    - "the office window lets in too much afternoon sun"
  "rug":
    - "the wooden floor is cold on my bare feet"
    - "the living room floor looks bare and echoes"
    - "I want something soft for the kids to play on the floor"
  "doormat":
    - "people keep tracking mud into the hallway"
    - "I want guests to wipe their feet before coming in"
    - "our muddy boots are dirtying the entrance"
  "clock":
    - "I want to know what time it is"
    - "I keep losing track of the hour in the kitchen"
    - "is it time to leave yet, I can't tell the hour"
  "wall clock":
    - "the kitchen needs a way to see the time from anywhere"
    - "I want to hang something on the wall to tell the time"
    - "the classroom needs a big timepiece everyone can see"
  "alarm clock":
    - "I have an early flight and must wake up at five"
    - "I keep oversleeping and missing the bus"
    - "I need something to wake me for my job interview"
  "picture frame":
    - "I want to display this wedding photo on my desk"
    - "this print would look nice hung on the wall under glass"
    - "I want to give grandma a photo of the kids to put out"
  "painting":
    - "this bare wall needs some art on it"
    - "I want a landscape on canvas above the fireplace"
    - "the living room walls look empty and dull"
  "poster":
    - "my teenager wants to decorate her bedroom wall with her favourite band"
    - "I want a big printed movie image on my dorm wall"
    - "the classroom wall needs a large printed chart"
  "vase":
    - "I want to put these roses in water"
    - "the mantelpiece needs a decorative ornament"
    - "someone gave me flowers and I need to put them somewhere"
  "flower vase":
    - "these cut tulips need water so they don't wilt"
    - "I just got a bouquet and need to put the stems in water"
    - "the table centrepiece needs fresh flowers standing in water"
  "plant":
    - "the room feels lifeless and needs some greenery"
    - "I want something green and living on my office desk"
    - "I'd like to freshen up the air with some leaves in the corner"
  "flowers":
    - "it's my wife's birthday and I want to bring something pretty"
    - "I want to brighten up the kitchen table with some colour"
    - "my friend is in hospital and I'd like to cheer her up"
  "bouquet":
    - "I want to give my girlfriend something romantic for our anniversary"
    - "the bride needs something to carry down the aisle"
    - "I'm visiting my mum on Mother's Day and want a lovely gift"
  "cactus":
    - "I want some greenery but I always forget to water it"
    - "my sunny windowsill needs a spiky desert plant"
    - "I'd like a low-maintenance plant for my desk"
  "candle holder":
    - "I need something safe to stand these candles in"
    - "the candle keeps falling over and dripping wax on the table"
    - "I want to set out candles for a romantic dinner"
  "fireplace":
    - "it's freezing and I want to burn some logs for warmth"
    - "I want a cosy crackling fire in the living room"
    - "we'd like to hang the stockings where the fire burns"
  "radiator":
    - "the room is cold, I want the central heating on in here"
    - "my wet gloves need drying on something warm"
    - "I want to warm my towel before my shower"
  "heater":
    - "the spare room is freezing cold"
    - "my feet are cold under the desk in winter"
    - "the garage is too cold to work in"
  "fan":
    - "it's so hot and stuffy in my room"
    - "I'm sweating at my desk and want a breeze"
    - "the air isn't moving and I can't sleep in this heat"
  "ceiling fan":
    - "the bedroom is hot and the air needs circulating from above"
    - "I want a cool breeze across the whole room in summer"
    - "the living room is stuffy, the air needs moving overhead"
  "air conditioner":
    - "it's a heatwave and the flat is unbearably hot"
    - "I want to cool the whole room down in this summer heat"
    - "the office is sweltering and everyone is sweating"
  "humidifier":
    - "the air is so dry my skin and throat hurt"
    - "my baby has a stuffy nose and the air is dry"
    - "the heating dries out the air in winter"
  "dehumidifier":
    - "there's damp and mould on the bedroom walls"
    - "the basement smells musty and the air is too moist"
    - "the washing won't dry indoors because the air is so damp"
  "air purifier":
    - "my hay fever is terrible because of the pollen indoors"
    - "the smoke from the wildfire is getting into the house"
    - "I'm allergic to dust and pet hair in the air"
  "thermostat":
    - "the house is too warm, I want to turn the heating down"
    - "I want the heating to come on at six each morning"
    - "it's chilly in here, let's raise the temperature setting"
  "doorbell":
    - "visitors knock but we can't hear them from the kitchen"
    - "I want to know when the delivery person arrives"
    - "the guests need a way to let us know they are here"
  "door":
    - "I want to go out into the garden"
    - "I need some privacy, please close the room off"
    - "the guests are here, someone let them in"
  "window":
    - "it's stuffy in here and I want some fresh air"
    - "I want to let more daylight into the room"
    - "I want to look out and see if it's raining"
  "stairs":
    - "I need to get up to the first floor"
    - "the bedrooms are on the floor above us"
    - "I want to go down to the basement on foot"
  "elevator":
    - "I can't climb all these steps with my bad knee"
    - "we need to get the wheelchair up to the fifth floor"
    - "the heavy suitcases need to go up to the tenth floor"
  "wreath":
    - "I want to decorate the front door for Christmas"
    - "we need a ring of holly and pine cones for the holidays"
    - "I'd like a festive circle of greenery to hang outside"
  "calendar":
    - "I keep forgetting my appointments and birthdays"
    - "what day of the month is the dentist visit"
    - "I want to plan the family's schedule for the month"
  "globe":
    - "my son wants to see where Australia is on the Earth"
    - "I want to teach the kids about countries and continents"
    - "we're planning a round-the-world trip and want to spin the Earth"
  "hourglass":
    - "I want to time the kids' turns in the board game"
    - "my son should brush his teeth for two minutes while sand runs"
    - "the game says each player has one minute of sand"
  "piggy bank":
    - "my daughter wants to save her pocket money coins"
    - "I want to teach my son to save for a new toy"
    - "the loose change is everywhere, I want somewhere to save it"
  "photo album":
    - "I want to look at our old holiday snaps"
    - "these printed photos are loose in a shoebox"
    - "grandma wants to show us pictures from her wedding"
  "scrapbook":
    - "I want to stick tickets and photos from our trip in a book"
    - "my daughter wants to make a memory book for her friend"
    - "I want to keep mementos from the baby's first year"
  "sculpture":
    - "the garden needs an artistic centrepiece"
    - "I'd like a carved art piece for the lobby"
    - "the shelf needs a decorative bronze figure"
  "broom":
    - "there are crumbs all over the kitchen floor"
    - "the patio is covered in leaves and dust"
    - "I need to sweep up the sawdust in the garage"
  "dustpan":
    - "I've swept the dirt into a pile and need to pick it up"
    - "a glass broke and I need to scoop up the pieces"
    - "I need to collect the pile of crumbs I just swept"
  "mop":
    - "I spilled juice all over the kitchen tiles"
    - "the floor is sticky and needs a wet clean"
    - "muddy footprints are all over the hallway tiles"
  "bucket":
    - "I need to carry soapy water to wash the car"
    - "the roof is leaking and water is dripping on the floor"
    - "I want to fill something with water for the mop"
  "vacuum cleaner":
    - "the carpet is covered in crumbs and dog hair"
    - "there's dust all over the rug in the living room"
    - "I spilled a bag of rice on the carpet"
  "robot vacuum":
    - "I want the floors cleaned automatically while I'm at work"
    - "I'm too busy to clean the floors every day myself"
    - "the pet hair builds up daily and I want it cleaned on its own"
  "duster":
    - "the bookshelves are covered in a layer of dust"
    - "the top of the picture frames is dusty"
    - "I want to dust the ornaments and the lampshade"
  "scrub brush":
    - "the grout between the bathroom tiles is grimy"
    - "the burnt food is stuck hard on this pan"
    - "the muddy boots need a good scrub"
  "cleaning cloth":
    - "I need to wipe down the kitchen counter"
    - "there's a sticky ring on the table from a mug"
    - "I want to polish my glasses and the screen"
  "spray bottle":
    - "my plants need a fine mist of water on their leaves"
    - "I want to dampen the shirts before ironing"
    - "I need to mix a homemade cleaner and spray it"
  "cleaning spray":
    - "the cooker top is greasy and grimy"
    - "the kitchen counters are dirty and need disinfecting"
    - "there are sticky marks all over the table"
  "bleach":
    - "the toilet bowl is stained and needs disinfecting"
    - "there's black mould on the shower grout"
    - "my white towels have gone grey and need whitening"
  "glass cleaner":
    - "the bathroom mirror is covered in streaks and smudges"
    - "the windows are smeared with fingerprints"
    - "the glass table shows every smear"
  "squeegee":
    - "I want to wipe the water off the shower screen"
    - "the windows are wet and streaky after washing"
    - "I need to pull the water off the glass door"
  "laundry basket":
    - "my dirty clothes are piling up on the bedroom floor"
    - "I need to carry the washing to the machine"
    - "the clean clothes need taking out to the line"
  "laundry detergent":
    - "I'm about to run a load of dirty clothes"
    - "my son's football kit is covered in mud and needs washing"
    - "the machine is full of clothes and needs soap"
  "fabric softener":
    - "my towels come out of the wash stiff and scratchy"
    - "I want the laundry to smell fresh and feel soft"
    - "the sweaters feel rough after washing"
  "washing machine":
    - "I have a big pile of dirty laundry"
    - "the sheets need a hot wash"
    - "my work uniform is dirty and I need it clean for tomorrow"
  "tumble dryer":
    - "it's raining and the wet washing won't dry outside"
    - "I need my jeans dry in an hour"
    - "the clean towels are still damp from the wash"
  "clothes hanger":
    - "I want to hang up this shirt so it doesn't crease"
    - "my new dress needs to go in the wardrobe"
    - "guests need somewhere to hang their jackets in the closet"
  "clothes pegs":
    - "the washing keeps blowing off the line"
    - "I need to pin the wet sheets on the line"
    - "I want to clip the socks onto the washing line"
  "clothesline":
    - "it's sunny and I want to dry the washing outside"
    - "the wet sheets need stringing up in the garden to dry"
    - "I want to hang the laundry out in the fresh air"
  "clothes airer":
    - "it's raining, I need to dry the washing indoors"
    - "my flat has no garden to dry clothes outside"
    - "these delicate sweaters must dry flat and not go in the machine"
  "iron":
    - "my shirt is full of creases for the interview"
    - "these trousers are wrinkled and need pressing"
    - "I want a crisp crease in my son's school shirt"
  "ironing board":
    - "I need a flat padded surface to press my shirts on"
    - "the kitchen table is too small to press the tablecloth"
    - "I want to press my wrinkled clothes"
  "lint roller":
    - "my black coat is covered in cat hair"
    - "there's fluff all over my dark trousers"
    - "the dog's hair is stuck to my suit before the meeting"
  "sewing kit":
    - "a button fell off my shirt"
    - "my trouser hem has come undone"
    - "I need to mend a small tear while I'm travelling"
  "needle":
    - "I need to sew this button back on by hand"
    - "I want to stitch up a hole in my sock"
    - "I need something sharp to pass the thread through the fabric"
  "thread":
    - "a button came off and I need to sew it back on"
    - "I'm mending a tear and need something to stitch with"
    - "the seam has come apart and I need to stitch it up"
  "pins":
    - "I need to hold the fabric pieces together before sewing"
    - "my hem needs marking up before I stitch it"
    - "my strap broke and I need to fasten it quickly"
  "sewing machine":
    - "I want to make curtains from this fabric quickly"
    - "I'm making a dress and hand stitching would take forever"
    - "I need to hem these jeans with a strong straight stitch"
  "yarn":
    - "I want to knit a scarf for my grandson"
    - "I'm starting a crochet project and need material"
    - "my knitting needs another ball to finish the jumper"
  "knitting needles":
    - "I want to knit a warm jumper this winter"
    - "grandma wants to make a scarf from this yarn"
    - "I'm learning to cast on stitches and purl"
  "crochet hook":
    - "I want to crochet a granny square blanket"
    - "I'm making an amigurumi toy from yarn"
    - "I need to hook loops of yarn into a doily"
  "fabric":
    - "I want to sew new cushion covers"
    - "I need material to make a costume for the school play"
    - "I'm patching a hole and need a piece of material"
  "button":
    - "my shirt is missing one at the cuff"
    - "my coat won't close because one fell off"
    - "I need a small round fastener to sew on my cardigan"
  "zipper":
    - "the fly on my jeans is broken"
    - "my jacket won't do up because the fastener broke"
    - "I'm sewing a bag and need a closure that slides shut"
  "shoe polish":
    - "my leather shoes look dull and scuffed"
    - "I want my boots to shine for the wedding"
    - "the army inspection needs gleaming black footwear"
  "shoe brush":
    - "my boots are caked with dried mud"
    - "I want to brush the dust off my suede shoes"
    - "I need to buff the polish into my leather shoes"
  "toolbox":
    - "I'm going to fix a few things around the house"
    - "the plumber needs all his tools in one place"
    - "my tools are scattered all over the garage"
  "hammer":
    - "I need to knock this nail into the wall for a picture"
    - "the fence post nail is sticking out and needs banging in"
    - "I want to drive nails into these planks"
  "mallet":
    - "I need to tap the tent pegs into the ground"
    - "I want to knock the chisel without damaging the handle"
    - "these wooden joints need knocking together gently"
  "screwdriver":
    - "the cabinet door hinge is loose and needs tightening"
    - "I need to open the battery cover on the toy"
    - "the screw on my glasses frame has come loose"
  "phillips screwdriver":
    - "this screw has a cross-shaped slot in the head"
    - "the plus-shaped screws on the laptop need undoing"
    - "the flat-pack shelf uses cross-head screws"
  "flathead screwdriver":
    - "this old screw has a single straight slot"
    - "I need to pry open the paint can lid"
    - "the plug's terminal screw has a single slotted head"
  "wrench":
    - "this nut on the bike wheel is too tight for my fingers"
    - "I need to loosen the bolt on the lawnmower"
    - "the tap nut under the sink needs tightening"
  "adjustable wrench":
    - "these nuts are all different sizes and I have one tool"
    - "I need to grip a hexagonal nut of unknown size"
    - "the plumbing fitting needs gripping but I don't know the size"
  "pipe wrench":
    - "the rusty pipe joint won't turn by hand"
    - "I need to grip and twist this round metal pipe"
    - "the plumber needs to unscrew the old water pipe"
  "socket wrench":
    - "I need to remove the wheel nuts on the car"
    - "these bolts are deep in the engine and need a quick clicking tool"
    - "I want to tighten the bolts on the bike frame fast"
  "allen key":
    - "this flat-pack wardrobe has screws with hexagonal holes"
    - "the bike seat is held by a six-sided socket screw"
    - "I'm assembling the IKEA bookcase and need the little L-shaped tool"
  "pliers":
    - "I need to bend this wire into a hook"
    - "the nail is stuck and I want to grip and pull it out"
    - "my fingers can't get a grip on this tiny nut"
  "wire cutters":
    - "I need to snip this metal wire to length"
    - "the wire for the garden fence needs cutting to length"
    - "I want to trim the ends of the cable ties cleanly"
  "wire stripper":
    - "I need to remove the plastic coating from these wires"
    - "the electrician must expose the copper ends of the cable"
    - "I want to bare the ends of the wire to connect the plug"
  "measuring tape":
    - "I need to know if the sofa will fit through the door"
    - "I want to find the width of the window for new curtains"
    - "how long is this room, I need the exact length"
  "ruler":
    - "I need to draw a straight line on this paper"
    - "my son's geometry homework needs a line measured in centimetres"
    - "how long is this photo, I need it in inches"
  "yardstick":
    - "I want to measure out three feet of fabric"
    - "I need a long stick with inches marked on it"
    - "the garden bed needs measuring in yards"
  "spirit level":
    - "I want to make sure the shelf is perfectly straight"
    - "the picture frame looks crooked on the wall"
    - "is this table top even or sloping, I need to check"
  "square":
    - "I need to check this corner is exactly ninety degrees"
    - "I want to mark a right-angled cut across the plank"
    - "the frame joints must be perfectly at right angles"
  "saw":
    - "I need to cut this plank of wood in half"
    - "this branch needs cutting off the tree"
    - "the shelf board is too long and needs trimming"
  "hacksaw":
    - "I need to cut through this metal pipe"
    - "the rusty bolt won't come off so I'll cut through it"
    - "this steel rod needs cutting to length"
  "chainsaw":
    - "a big tree fell across the driveway in the storm"
    - "I want to cut these thick logs for the winter"
    - "the old oak tree needs felling"
  "power drill":
    - "I need to make a hole in the wall for a wall plug"
    - "I want to bore holes in the wood for the shelf"
    - "mounting the TV bracket needs holes in the brick"
  "drill bits":
    - "the masonry tip is broken and I can't make holes in the wall"
    - "I need a smaller size tip to make a pilot hole"
    - "the drill is useless without a cutting tip fitted"
  "electric screwdriver":
    - "I have forty screws to drive into this flat-pack unit"
    - "my wrist hurts from turning screws by hand"
    - "I want to put the cupboard together faster with a battery tool"
  "jigsaw":
    - "I need to cut a curved shape out of this plywood"
    - "I want to cut a round hole in the worktop for the sink"
    - "I'm making a wooden sign with wavy edges"
  "circular saw":
    - "I need to rip long straight cuts through these boards"
    - "the sheets of plywood need cutting quickly and straight"
    - "I'm building a deck and have lots of boards to cut"
  "sander":
    - "the wooden table top is rough and splintery"
    - "I want to smooth the edges before varnishing"
    - "the old paint on the door needs rubbing down"
  "file":
    - "the edge of this metal bar is sharp and rough"
    - "I need to smooth a burr off the cut pipe"
    - "the key is slightly too big and needs grinding down by hand"
  "chisel":
    - "I need to carve out a slot in the wood for a hinge"
    - "I want to carve a shape into this block of wood"
    - "the joint needs a square notch cut into the beam"
  "utility knife":
    - "I need to cut open this cardboard box"
    - "the carpet needs trimming along the wall"
    - "I want to slice through the packing tape on this parcel"
  "scissors":
    - "I need to cut this piece of paper in half"
    - "I want to snip the string off the parcel"
    - "my daughter wants to cut out shapes for her craft"
  "crowbar":
    - "the lid of this wooden crate is nailed shut"
    - "I need to prise off these old floorboards"
    - "the stuck door needs levering open"
  "axe":
    - "I need to chop logs for the fireplace"
    - "the kindling needs splitting for the campfire"
    - "this small tree needs chopping down"
  "clamp":
    - "I need to hold these glued pieces together while they dry"
    - "the board keeps slipping while I saw it"
    - "I want to fix the wood firmly to the table edge"
  "vise":
    - "I need to hold this metal rod firmly while I file it"
    - "the workpiece won't stay still on the workbench"
    - "I need jaws bolted to the bench to grip this pipe"
  "workbench":
    - "I need a sturdy surface in the garage for my projects"
    - "I want somewhere solid to saw and hammer"
    - "my woodwork hobby needs a proper work surface"
  "nails":
    - "I want to fix these planks together with a hammer"
    - "I need to hang a picture and need something to hammer in"
    - "the loose floorboard needs fastening down"
  "screws":
    - "I need to fix this bracket to the wall"
    - "the hinge needs fasteners to attach to the door frame"
    - "I want to fasten the shelf to the wood with a screwdriver"
  "bolts":
    - "I need to fasten these metal parts together with nuts"
    - "the bed frame is missing a couple of fixings"
    - "the trailer hitch needs fixing with strong threaded fasteners"
  "washers":
    - "the nut keeps pulling through the soft wood"
    - "the tap is dripping and the rubber ring inside is worn"
    - "I need thin metal rings to spread the load under the bolt"
  "hooks":
    - "I want to hang my mugs under the cupboard"
    - "I need somewhere on the wall to hang keys and dog leads"
    - "the bathroom needs something to hang the towels on"
  "duct tape":
    - "the hose has a leak and I need a quick patch"
    - "I need to tape this cardboard box shut very firmly"
    - "the torn tent needs a strong waterproof fix"
  "masking tape":
    - "I'm painting the wall and want to protect the skirting board"
    - "I want to mark the edges before I paint the stripes"
    - "I want to label the moving boxes with something I can write on"
  "electrical tape":
    - "this wire's insulation is damaged and exposed"
    - "I need to wrap the joined electrical wires safely"
    - "the charger cable is frayed and the wires are showing"
  "tape":
    - "I need to stick this poster to the wall"
    - "I want to seal the envelope and wrap the present"
    - "the torn page in my book needs mending with something sticky"
  "glue":
    - "the handle broke off my favourite mug"
    - "I need to stick these paper shapes together for my craft"
    - "the sole of my shoe is coming loose"
  "glue gun":
    - "I'm making a wreath and need to stick on the pine cones"
    - "the kids' craft project needs fast melted adhesive"
    - "I want to stick felt and beads onto the costume quickly"
  "soldering iron":
    - "I need to join these electronic wires permanently"
    - "the wire came off the circuit board"
    - "I'm building an electronics kit and need to fix components"
  "multimeter":
    - "I want to check if this battery is still charged"
    - "the socket may be dead and I want to measure the voltage"
    - "I need to test if this wire has a break in it"
  "extension cord":
    - "the lamp's plug doesn't reach the socket"
    - "I need to power the lawnmower at the end of the garden"
    - "there aren't enough outlets for all my chargers"
  "cable":
    - "I want to connect the laptop to the TV"
    - "the printer needs connecting to the computer"
    - "my phone needs a lead to plug into the charger"
  "rope":
    - "I need to tie the boat to the dock"
    - "we want to hang a swing from the tree branch"
    - "the load on the roof rack needs tying down"
  "bungee cord":
    - "I need to strap the bags to the bike rack"
    - "the tarp on the trailer keeps blowing off"
    - "the suitcase needs fastening onto the roof rack with stretchy straps"
  "zip ties":
    - "the cables behind my desk are a tangled mess"
    - "I want to quickly bundle these wires together"
    - "I need to fasten the sign to the fence quickly"
  "chain":
    - "I need to secure my bike to the railings"
    - "the heavy gate needs securing with metal links"
    - "we need to tow the log out with heavy metal links"
  "padlock":
    - "I want to secure the garden shed door"
    - "my gym locker needs securing so nobody takes my things"
    - "the suitcase zip needs fastening so nobody opens it"
  "ladder":
    - "I need to reach the gutters on the roof"
    - "the ceiling light bulb is too high to reach"
    - "I want to paint the top of the wall near the ceiling"
  "wheelbarrow":
    - "I need to move a pile of soil across the garden"
    - "these bags of compost are too heavy to carry"
    - "I want to cart bricks and rubble to the skip"
  "hand truck":
    - "these heavy boxes need moving to the van"
    - "I need to wheel the fridge out of the kitchen"
    - "the stack of crates is too heavy to carry by hand"
  "paint can":
    - "I want to give the bedroom walls a fresh new colour"
    - "the fence needs a new coat of colour"
    - "I need the tin of blue emulsion for the nursery"
  "paintbrush":
    - "I need to paint the window frames neatly"
    - "my daughter wants to paint a picture"
    - "the corners of the wall need painting carefully"
  "paint roller":
    - "I want to paint this big wall quickly and evenly"
    - "the ceiling needs a fresh coat fast"
    - "I have a whole room of walls to cover in paint"
  "paint tray":
    - "I need somewhere to pour paint for the roller"
    - "the roller needs loading with paint evenly"
    - "I need a shallow dish with a ridged slope for the paint"
  "drop cloth":
    - "I don't want paint dripping on the carpet"
    - "the furniture needs covering while we decorate"
    - "I need to protect the floor before painting the ceiling"
  "caulk gun":
    - "there's a gap between the bath and the tiles that leaks"
    - "the window frame has cracks letting in a draught"
    - "I need to squeeze out a bead of sealant"
  "putty knife":
    - "I need to fill these holes in the wall with filler"
    - "I want to scrape off the flaking old paint"
    - "the old wallpaper needs scraping off"
  "stud finder":
    - "I want to hang a heavy mirror and must find the wooden beams"
    - "where are the joists behind this plasterboard wall"
    - "I need to know where the supports are before drilling"
  "work light":
    - "it's too dark under the car to see what I'm doing"
    - "the attic has no light and I need to work up there"
    - "I need bright light on my repair job in the basement"
  "generator":
    - "there's a power cut and the fridge has gone off"
    - "we're camping off-grid and need electricity"
    - "the building site has no mains power for the tools"
  "air compressor":
    - "my car tyres are low on air"
    - "I need to power the nail gun in the workshop"
    - "the paddling pool needs inflating quickly"
  "pressure washer":
    - "the patio is green with moss and grime"
    - "the car is caked in mud after the trip"
    - "the decking is dirty and slippery"
  "welding mask":
    - "I'm welding and the sparks could blind me"
    - "the arc light is too bright for my eyes"
    - "I need to protect my face while joining metal with heat"
  "tool belt":
    - "I keep climbing down the ladder to fetch my tools"
    - "I want my hammer and screws at my waist while I work"
    - "I need my hands free but my tools within reach"
  "safety harness":
    - "I'm working on the roof and could fall"
    - "I am washing windows on the fourth floor from outside"
    - "I need to be secured while climbing the scaffold"
  "firewood":
    - "I want to get a cozy fire going in the fireplace tonight"
    - "the wood stove is cold and there is nothing to burn"
    - "we are camping and need something dry to feed the campfire"
  "garden hose":
    - "the flower beds are bone dry and need a long drink"
    - "I want to rinse the mud off the car in the driveway"
    - "the vegetable patch at the far end of the yard needs watering"
  "watering can":
    - "the potted herbs on the windowsill look thirsty"
    - "my houseplants are drooping because nobody watered them"
    - "I need to give the seedlings a gentle sprinkle of water"
  "sprinkler":
    - "the lawn is turning brown in this heat"
    - "I want the grass watered while I am away at work"
    - "the kids want to run through some water on the lawn"
  "rake":
    - "the lawn is covered in fallen autumn leaves"
    - "I need to gather the grass clippings into a pile"
    - "the soil in the new bed needs to be levelled out"
  "leaf blower":
    - "dry leaves keep piling up on the driveway and patio"
    - "I want to clear the leaves off the path quickly without sweeping"
  "lawn mower":
    - "the grass in the backyard has grown far too long"
    - "the lawn needs cutting before the garden party on Saturday"
    - "the front yard looks shaggy and untidy"
  "hedge trimmer":
    - "the hedges along the fence have grown wild and bushy"
    - "I want to shape the overgrown bushes by the front door"
  "pruning shears":
    - "the rose bush has dead stems that need snipping off"
    - "I want to cut back a few small branches on the apple tree"
    - "I'd like to cut some fresh flowers from the garden for a vase"
  "shovel":
    - "I need to dig a big hole to plant this young tree"
    - "there is a pile of gravel to move into the wheelbarrow"
    - "we have to dig a trench along the side of the house"
  "spade":
    - "I need to dig over the vegetable bed before planting"
    - "I want to cut a neat edge along the lawn border"
    - "this shrub needs to be dug up and moved"
  "trowel":
    - "I want to plant these little bulbs in the flower bed"
    - "I need to scoop some soil into this small planter"
    - "a few seedlings need small holes dug for them"
  "hoe":
    - "weeds are taking over the vegetable rows"
    - "I need to chop out the weeds between the carrots"
    - "the crust on the soil needs to be broken up for sowing"
  "pitchfork":
    - "the horse stall needs fresh straw spread around"
    - "I have to toss this pile of hay onto the cart"
    - "the compost heap needs turning over"
  "garden fork":
    - "the soil in the bed is packed hard and needs loosening"
    - "I want to lift the potatoes out of the ground"
    - "I need to turn over the earth before planting"
  "flower pot":
    - "I bought a little plant and it needs a home"
    - "this houseplant has outgrown its container"
    - "I want to grow some herbs on the balcony"
  "seeds":
    - "I want to start growing tomatoes and lettuce this spring"
    - "the empty flower bed needs something planted in it"
    - "the kids want to grow sunflowers of their own"
  "fertilizer":
    - "my plants look pale and are not growing well"
    - "the lawn needs feeding to come back green"
    - "I want bigger tomatoes this year"
  "potting soil":
    - "I am repotting my houseplants and need fresh earth"
    - "the new planter on the balcony is empty and needs filling"
    - "I want to start some seedlings indoors in trays"
  "garden gnome":
    - "I want a cheerful little ornament for the flower bed"
    - "the garden looks bare and needs a funny decoration"
  "bird feeder":
    - "I'd love to see more birds visiting the garden in winter"
    - "the little songbirds look hungry when it snows"
    - "I want to hang some birdseed up in the tree"
  "birdhouse":
    - "I want the birds to nest in our garden this spring"
    - "the sparrows need a sheltered place to raise their chicks"
  "bird bath":
    - "the birds in the garden need water on hot days"
    - "I'd like somewhere for the sparrows to splash and drink"
  "grill":
    - "we want to cook burgers and sausages outside this evening"
    - "I want to char some steaks and corn in the backyard"
    - "we are having a cookout with the neighbours on Sunday"
  "charcoal":
    - "the outdoor cookout needs fuel before we can start the burgers"
    - "I need something to light up for grilling the steaks"
    - "I need black briquettes to get the fire going for grilling"
  "patio umbrella":
    - "the sun is beating down on the outdoor table"
    - "we need shade over the patio while we eat lunch"
    - "the garden table is too hot to sit at in the afternoon"
  "deck chair":
    - "I want to stretch out and relax in the sun by the pool"
    - "I'd like somewhere to recline on the beach or the terrace"
    - "I want to lie back and read in the garden"
  "picnic table":
    - "we want to eat our lunch outside in the yard"
    - "the family needs somewhere outdoors to sit and share a meal"
  "picnic basket":
    - "we are packing sandwiches and fruit to eat in the park"
    - "I need to carry lunch for four people to the lake"
    - "let's pack a meal for a day out in the countryside"
  "picnic blanket":
    - "we want to sit on the grass in the park and eat"
    - "the ground is damp and we need something to spread out"
    - "we are having lunch on the lawn at the outdoor concert"
  "cooler":
    - "the drinks will get warm on the beach without ice"
    - "I need to keep the food cold on our road trip"
    - "we are taking cold beer and snacks to the lake"
  "tent":
    - "we are going camping and need somewhere to sleep"
    - "we need shelter for the night on our hiking trip"
    - "the kids want to sleep out in the garden tonight"
  "camping stove":
    - "we need to cook dinner at the campsite"
    - "I want to boil water for coffee on the hiking trip"
    - "there is no kitchen where we are camping this weekend"
  "camp chair":
    - "I need something folding to sit on around the campfire"
    - "we are going to watch the match outdoors and need seats"
    - "I want a seat I can carry to the lake and fold up"
  "mailbox":
    - "I am waiting for a letter and want to check if it came"
    - "the postman needs somewhere to leave our post"
    - "I need to post this letter before the collection time"
  "fence":
    - "the dog keeps running out of the yard"
    - "I want more privacy from the neighbours in the garden"
    - "we need to mark where our property ends"
  "gate":
    - "I need to get into the backyard from the street"
    - "the dog might get out if the yard is left open"
    - "the delivery driver needs to get into the garden"
  "shed":
    - "the garden tools need somewhere to be stored out of the rain"
    - "I need a small outbuilding to lock things away in the yard"
    - "I need somewhere to store the garden furniture for winter"
  "fountain":
    - "I'd love the sound of splashing water in the garden"
    - "the courtyard needs a decorative water feature"
  "swing":
    - "my daughter wants to go back and forth high in the air"
    - "the kids want something to sit on and rock in the playground"
    - "I want to hang a seat from the big tree branch"
  "slide":
    - "the kids want to whoosh down something at the playground"
    - "my son wants to climb the ladder and zoom down"
  "sandbox":
    - "the toddler wants to dig and build sandcastles in the backyard"
    - "the kids want a patch of sand to play in at home"
  "trampoline":
    - "the kids want to bounce high in the backyard"
    - "my son has too much energy and wants to jump around"
  "snow shovel":
    - "the driveway is buried under a foot of snow"
    - "I need to clear the front steps after the blizzard"
    - "the car is snowed in and the path is blocked"
  "ice scraper":
    - "the car windscreen is frozen over this morning"
    - "I can't see out of the car windows because of the frost"
  "sled":
    - "the kids want to slide down the snowy hill"
    - "it snowed and we want to race down the slope in the park"
    - "I need to pull my toddler across the snow"
  "skis":
    - "we are going down the slopes on our winter holiday"
    - "I want to glide across the snowy trails cross-country"
    - "I booked a lesson at the ski resort"
  "snowboard":
    - "I want to ride down the mountain on one board"
    - "we are going to the terrain park to do jumps in the snow"
  "car":
    - "I need to drive to the supermarket across town"
    - "we have to get to the airport with all our luggage"
    - "I have to pick the kids up from school by road"
  "truck":
    - "we need to haul a heavy load of bricks to the building site"
    - "all this furniture has to be moved to the new house"
    - "the goods must be delivered to the warehouse by road"
  "van":
    - "we need to move a sofa and some boxes across town"
    - "our band has to get eight people and the gear to the gig"
    - "I have to deliver a load of parcels today"
  "bus":
    - "I need to get to the city centre on public transport"
    - "forty students have to travel together on the school trip"
    - "I don't drive and need a ride to work cheaply"
  "motorcycle":
    - "I want to ride fast down the highway on two wheels"
    - "I want to zip through the traffic on a powered two-wheeler"
  "scooter":
    - "I want to zip around town without looking for parking"
    - "I need a small motorised ride for my commute through the city"
  "bicycle":
    - "I want to pedal to work instead of driving"
    - "we want to go for a ride along the river path"
    - "I'd like some exercise and fresh air cycling around the park"
  "tricycle":
    - "my three-year-old wants to pedal around the yard"
    - "my toddler is too young to balance on two wheels"
  "skateboard":
    - "my son wants to practise tricks at the skate park"
    - "I want to roll down the street and do an ollie"
  "kick scooter":
    - "my daughter wants to push herself along the pavement with one foot"
    - "the kids want to scoot to school on the sidewalk"
  "wheel":
    - "the cart won't roll because one is missing"
    - "this wobbly rim on the trolley needs replacing"
  "tire":
    - "the rubber on this wheel is worn down and bald"
    - "the car has a puncture and the rubber needs replacing"
  "spare tire":
    - "we have a flat on the motorway and need a replacement"
    - "I got a puncture on the way home and need to swap the wheel"
  "bicycle pump":
    - "my bike tyres are soft and need air"
    - "the football has gone flat and needs inflating"
    - "I need to pump up the tires on my bicycle"
  "car jack":
    - "I need to lift the car off the ground to change the wheel"
    - "we have a flat and need to raise the car"
  "jumper cables":
    - "my car battery is dead and the engine won't start"
    - "I left the headlights on and now the car won't turn over"
    - "the neighbour's car can give my flat battery a boost"
  "tow rope":
    - "the car broke down and needs pulling to the garage"
    - "our car is stuck in the mud and another car must drag it out"
  "traffic cone":
    - "there is a pothole in the road and drivers need warning"
    - "I want to mark off this area of the car park for an event"
    - "nobody should drive over the wet paint on this lane"
  "parking meter":
    - "I need to pay for parking on this street"
    - "where do I put coins for two hours of street parking"
  "fire hydrant":
    - "the firefighters need to hook up to a water supply"
    - "there's a fire and the fire crew needs water from the street"
  "street lamp":
    - "the street is pitch dark and I can't see the pavement"
    - "this road needs lighting at night so people feel safe"
  "stop sign":
    - "drivers need to halt at this dangerous junction"
    - "the corner needs a red octagon so cars come to a standstill"
  "traffic light":
    - "cars at this crossroads need to know when to go"
    - "pedestrians have to wait for the green man to cross"
  "boat":
    - "we want to sail out onto the lake for the afternoon"
    - "I need to get across the water to the island"
    - "we want to go out on the sea to watch dolphins"
  "kayak":
    - "I want to paddle down the river on my own"
    - "we are exploring the rapids in a narrow one-person craft"
  "canoe":
    - "we want to paddle across the lake together"
    - "two of us want to glide along the quiet river in an open craft"
  "paddle":
    - "I need something to move the kayak through the water"
    - "I lost mine and can't steer the canoe"
  "oar":
    - "I need to row the rowing boat back to the dock"
    - "I have to pull us across the pond in the little rowboat"
  "forklift":
    - "these heavy pallets must be lifted onto the top rack"
    - "we need to load the crates onto the lorry in the warehouse"
    - "this load is far too heavy to lift by hand"
  "pallet":
    - "the boxes need to be stacked on a wooden base for shipping"
    - "I need a flat wooden platform to stack goods for the forklift"
  "pallet jack":
    - "I need to roll this loaded pallet across the warehouse floor"
    - "the delivery on a pallet has to be moved into the store room"
  "tractor":
    - "the field needs ploughing before we sow the crops"
    - "the farm trailer has to be pulled to the barn"
  "golf cart":
    - "we want to drive between holes on the golf course"
    - "grandpa can't walk the whole course and needs a ride"
  "shopping cart":
    - "I have a big list of groceries to buy at the supermarket"
    - "my arms are full of food and shopping in the store"
  "stroller":
    - "I want to take the baby for a walk in the park"
    - "my toddler gets tired walking and needs to be pushed"
    - "the baby fell asleep and I still have errands in town"
  "car seat":
    - "we have to drive the baby home from the hospital safely"
    - "my toddler needs to be buckled in properly for the drive"
  "laptop":
    - "I need to work on my report on the train"
    - "I want to answer emails from the sofa"
    - "I have to bring my work to the meeting and present it"
  "computer":
    - "I need to write an essay and browse the internet at my desk"
    - "I have to do my taxes online this evening"
    - "I want to edit photos at my home office workstation"
  "monitor":
    - "the text is too small and I want a bigger display for my laptop"
    - "I need a second display at my desk to see two documents"
  "keyboard":
    - "I have a lot of typing to do on the computer"
    - "the keys on my laptop are broken and I need to type"
  "mouse":
    - "the touchpad is awkward and I want to point and click"
    - "I need to drag these files around on the computer"
  "mouse pad":
    - "the cursor jumps around on this glossy desk"
    - "I want a smooth surface to glide my pointer on"
  "printer":
    - "I need a hard copy of my boarding pass"
    - "the teacher wants the homework handed in on paper"
    - "I have to print the contract and sign it"
  "scanner":
    - "I need to turn this signed form into a digital file"
    - "I want to digitise all our old family photos"
    - "the bank wants an electronic copy of my passport"
  "projector":
    - "I need to show my slides on the wall to the whole room"
    - "we want to have a movie night on a big white wall"
    - "the class needs to see my presentation at once"
  "projector screen":
    - "the wall is patterned and the projected image looks bad"
    - "we need a white surface to project the film onto"
  "whiteboard":
    - "I want to sketch out our plan for the team meeting"
    - "I need a big surface to write on during the brainstorm"
    - "the class needs to see the maths problem worked out"
  "whiteboard marker":
    - "I want to write on the wipe-clean board in the meeting room"
    - "the writing on the dry board needs to be erasable"
  "marker":
    - "I need to write a bold label on this cardboard box"
    - "I want to draw a thick outline on the poster"
    - "I need to write names on the moving boxes"
  "highlighter":
    - "I want to mark the important lines in my textbook"
    - "I need to make the key phrases in this contract stand out"
    - "I'm studying for exams and want to colour the main points"
  "blackboard":
    - "the teacher wants to write the lesson for the class with chalk"
    - "the cafe wants to write today's specials on the wall"
  "chalk":
    - "the kids want to draw hopscotch on the pavement"
    - "I need to write the lesson on the blackboard"
    - "the tailor needs to mark where to cut the fabric"
  "pen":
    - "I need to sign this form in ink"
    - "I want to jot down a phone number quickly"
    - "I have to fill in this application by hand"
  "pencil":
    - "I want to sketch a drawing that I can erase later"
    - "I need to mark where to drill on the wall"
    - "my son has a maths test and needs to write his answers"
  "colored pencils":
    - "my daughter wants to colour in her colouring book"
    - "the kids want to draw a rainbow with lots of colours"
    - "I want to shade my sketch with different hues"
  "eraser":
    - "I made a mistake in pencil on my homework"
    - "I need to rub out these stray lines on my drawing"
  "pencil sharpener":
    - "my pencil tip is blunt and broken"
    - "all the colouring pencils are worn down to stubs"
  "notebook":
    - "I need something to write my lecture notes in"
    - "I want to keep all my class notes together in one place"
    - "I have to do my maths homework on lined pages"
  "notepad":
    - "I need to jot down a quick message while on the phone"
    - "I want to scribble a shopping list I can tear off"
    - "let me take a few notes during the meeting"
  "sticky notes":
    - "I want to leave a reminder on the fridge for my husband"
    - "I need to mark pages in this report with little flags"
    - "I want to stick a quick note on my monitor"
  "paper":
    - "the printer is empty and won't print"
    - "I need a blank sheet to draw on"
    - "the kids want to fold origami and aeroplanes"
  "envelope":
    - "I need to mail this letter to my grandmother"
    - "I want to put the cash gift inside something sealed"
    - "I have to send these documents by post"
  "stamp":
    - "I need to pay the postage to mail this letter"
    - "the post office won't deliver my envelope without postage paid"
  "letter":
    - "I want to write to my grandmother who has no email"
    - "I need to send a formal written message to the council"
  "postcard":
    - "I want to send greetings home from our holiday"
    - "I'd like to mail a short message with a picture of the beach"
  "greeting card":
    - "it's my friend's birthday and I want to send my wishes"
    - "I want to write a few kind words for the wedding couple"
    - "I need to send a thank-you note to my aunt"
  "folder":
    - "these loose papers keep getting mixed up"
    - "I want to keep my tax documents together in one place"
    - "I need to hand in my project pages neatly"
  "binder":
    - "I want to keep my hole-punched notes in order"
    - "all my class handouts need to be kept in rings"
  "clipboard":
    - "I need to fill out this form while standing"
    - "I am doing an inspection and need a firm surface to write on"
    - "I want to hold the checklist steady while I walk around"
  "stapler":
    - "I need to fasten these pages of my report together"
    - "I want to pin these sheets together at the corner"
    - "I need to put up a poster on the corkboard"
  "staples":
    - "the stapler is empty and won't fasten anything"
    - "I need a refill for the stapler"
  "paper clips":
    - "I want to hold these sheets together without making holes"
    - "I need to keep the receipts together with the invoice temporarily"
  "hole punch":
    - "I need to put holes in these pages for my binder"
    - "I want to file these handouts in rings"
  "tape dispenser":
    - "I need a strip of sticky tape to close this envelope"
    - "I want to stick this drawing on the wall"
    - "I am wrapping presents and need bits of sticky tape"
  "calculator":
    - "I need to add up all these receipts"
    - "my son needs help with a long multiplication"
    - "I want to work out how much each of us owes for dinner"
  "desk organizer":
    - "my desk is cluttered with pens and loose supplies"
    - "I want a place for my pencils, clips and sticky notes"
  "book":
    - "I want a good story to read in bed tonight"
    - "I'm bored on the long flight and want to read"
    - "I'd like to read something on the beach this afternoon"
  "textbook":
    - "I need to study chapter five before my biology exam"
    - "my daughter has history homework to read up on"
    - "I want to revise for the chemistry test"
  "dictionary":
    - "I don't know what this word means"
    - "I need to check how to spell this word"
    - "I'm learning French and want to translate a word"
  "magazine":
    - "I want something light to flip through in the waiting room"
    - "I'd like to read about fashion and celebrities"
  "newspaper":
    - "I want to read today's headlines over breakfast"
    - "I want to check the football results and the weather forecast"
    - "I need something to wrap the fish scraps in"
  "map":
    - "we are lost on the hiking trail and need to find the way"
    - "I want to plan our route through the mountains"
    - "I need to find which road leads to the village"
  "atlas":
    - "my son wants to find where Brazil is in the world"
    - "I want to look up the countries of Africa"
  "diary":
    - "I want to write down my private thoughts before bed"
    - "I'd like to record what happened on each day of our trip"
  "planner":
    - "I keep forgetting my appointments this week"
    - "I want to organise my schedule for the month"
    - "I need to write down my deadlines and meetings"
  "bookmark":
    - "I don't want to lose my place in this novel"
    - "I need to mark the page I stopped reading"
  "pencil case":
    - "my pens keep getting lost in the bottom of my school bag"
    - "I want to keep my pens, pencils and eraser together"
  "protractor":
    - "I need to measure this angle in my geometry homework"
    - "I want to draw a forty-five degree angle precisely"
  "compass":
    - "I need to draw a perfect circle for my geometry homework"
    - "I want to draw an arc with a fixed radius"
  "usb drive":
    - "I need to take these files to the print shop"
    - "I want to copy my presentation and carry it in my pocket"
    - "I need to move a few documents to another computer"
  "external hard drive":
    - "I want to back up all my photos in case my laptop dies"
    - "my computer is full and I need more storage space"
  "router":
    - "the wifi isn't working anywhere in the house"
    - "I want to connect my phone to the wireless internet at home"
  "modem":
    - "the house has no internet connection from the provider"
    - "I need to connect our home to the broadband line"
  "webcam":
    - "I have a video call with my boss and need to be seen"
    - "I want my family to see me on the video chat"
  "microphone":
    - "I need to record my voice for a podcast"
    - "the people at the back of the hall can't hear my speech"
    - "I want to sing karaoke tonight"
  "speaker":
    - "I want to play music loud enough for the whole room"
    - "the sound from my computer is too quiet"
  "bluetooth speaker":
    - "I want to play music from my phone at the beach"
    - "I want wireless music at the picnic"
  "tablet":
    - "I want to watch videos in bed on a touch screen"
    - "the kids want to play games on the long car trip"
    - "I'd like to read the news on something bigger than my phone"
  "e-reader":
    - "I want to carry hundreds of digital books on my holiday"
    - "I want to read an ebook without eye strain"
  "television":
    - "I want to watch the match tonight on the sofa"
    - "the kids want to watch cartoons"
    - "we want to watch the evening news"
  "remote control":
    - "I want to change the channel without getting up"
    - "the show is too loud and I want to turn the volume down"
  "game console":
    - "the kids want to play video games on the big screen"
    - "I want to play the new football game tonight"
  "video game controller":
    - "my friend came over and needs a second one to play"
    - "I need something to hold to steer my character in the game"
  "dvd player":
    - "I want to watch this old movie disc"
    - "we have a box of films on disc for movie night"
  "camera":
    - "I want to take photos at my sister's wedding"
    - "I want to take pictures of the birds in the park"
    - "I want to capture the sunset with a proper lens"
  "camcorder":
    - "I want to film my son's school play"
    - "I want to record a video of the wedding ceremony"
  "tripod":
    - "my photos are blurry because my hands shake"
    - "I want to take a group photo with everyone in it"
    - "I need to hold the camera steady for a long exposure"
  "binoculars":
    - "I want to watch the birds across the lake more closely"
    - "we are at the stadium and the players look tiny"
    - "I want to see the deer on the far hillside"
  "telescope":
    - "I want to look at the craters on the moon tonight"
    - "the kids want to see Saturn's rings"
  "microscope":
    - "I want to see the cells in this drop of pond water"
    - "my daughter wants to examine a leaf up close for science class"
  "magnifying glass":
    - "the print on this medicine label is too small to read"
    - "I want to look closely at this tiny splinter"
    - "grandma can't read the small writing on the map"
  "security camera":
    - "I want to see who keeps coming to the front door at night"
    - "someone broke into the shed and I want to record intruders"
  "walkie-talkie":
    - "we need to talk to each other across the campsite"
    - "the team has to stay in touch on the hike with no phone signal"
  "radio":
    - "I want to listen to the news and music in the kitchen"
    - "we need to call for rescue from the mountain"
    - "I want to hear the football commentary live"
  "record player":
    - "I want to listen to my old vinyl records"
    - "I found my father's vinyl albums and want to hear them"
  "cd player":
    - "I want to listen to my old music discs"
    - "I found a stack of compact discs in the attic"
  "paper shredder":
    - "I need to destroy old bank statements safely"
    - "these confidential documents must not be readable"
  "safe":
    - "I want to lock away my jewellery and passports"
    - "I need somewhere secure for cash and important documents"
  "cash register":
    - "the customer wants to pay for her groceries"
    - "I need to ring up sales at the shop counter"
  "trophy":
    - "our team won the tournament and needs a prize cup"
    - "the winner of the contest should get an award"
  "medal":
    - "the runners who finish the race deserve an award around their neck"
    - "I want to honour my son's achievement with something to wear"
  "flag":
    - "I want to show support for our country at the match"
    - "the team wants to wave their colours at the stadium"
  "banner":
    - "I want to put up a big welcome home message"
    - "we need to display the event name at the entrance"
  "sign":
    - "visitors keep getting lost looking for the exit"
    - "I want to let people know the floor is wet"
    - "we need to show the way to the party"
  "ball":
    - "the kids want to play catch in the garden"
    - "I want something to throw for the dog at the park"
    - "we need something round to kick around on the lawn"
  "football":
    - "we are playing a five-a-side soccer match after school"
    - "my son wants to practise kicking goals in the park"
    - "the boys want to play soccer on the field"
  "basketball":
    - "I want to shoot some hoops in the driveway"
    - "we are playing a pickup game at the court"
  "volleyball":
    - "we want to set up a game over the net on the beach"
    - "the team needs something to bump and spike at practice"
  "american football":
    - "we want to throw a spiral and play touchdown in the park"
    - "the guys want to play a game of gridiron on Sunday"
  "baseball":
    - "my son wants to practise pitching in the backyard"
    - "we need something small and hard to play catch with mitts"
  "baseball bat":
    - "I'm up to hit next in the softball game"
    - "my son wants to practise his swing at the batting cage"
  "baseball glove":
    - "my hand stings catching the hard ball at practice"
    - "I'm playing outfield and need to catch fly balls"
  "tennis racket":
    - "I have a tennis match at the club this afternoon"
    - "I want to hit some serves on the court"
  "tennis ball":
    - "we are playing tennis but lost all the fuzzy yellow ones"
    - "the dog wants something small and bouncy to fetch"
  "badminton racket":
    - "we want to play badminton in the garden"
    - "I need to hit the shuttle over the net"
  "shuttlecock":
    - "we have rackets but nothing to hit over the badminton net"
    - "the feathered birdie got stuck in the tree"
  "table tennis paddle":
    - "we want to play ping pong in the basement"
    - "I'm challenging my brother to a table tennis match"
  "golf club":
    - "I'm teeing off on the first hole this morning"
    - "I want to practise my swing at the driving range"
  "golf ball":
    - "I'm heading to the driving range to practise"
    - "I lost mine in the pond on the seventh hole"
  "hockey stick":
    - "I'm playing ice hockey at the rink tonight"
    - "the kids want to hit a puck around on the frozen pond"
  "frisbee":
    - "we want to throw a flying disc around on the beach"
    - "the dog loves catching a spinning disc in the park"
  "kite":
    - "it's a windy day and the kids want something to fly"
    - "we are going to the hill to play in the strong breeze"
  "jump rope":
    - "I want a quick cardio workout in the driveway"
    - "my daughter wants to practise skipping in the playground"
  "yoga mat":
    - "I want to do yoga in the living room"
    - "the floor is too hard for my stretching and sit-ups"
    - "I'm going to a pilates class"
  "dumbbells":
    - "I want to tone my arms with bicep curls at home"
    - "I need something to lift for my strength workout"
  "kettlebell":
    - "I want to do swings for a full-body workout"
    - "my trainer wants me to do goblet squats with a heavy weight"
  "barbell":
    - "I want to do heavy squats and bench presses"
    - "I'm training for a powerlifting competition"
  "resistance bands":
    - "I want a strength workout in my hotel room"
    - "the physiotherapist wants me to do gentle stretching exercises"
  "exercise bike":
    - "it's raining but I want to do a cycling workout"
    - "I want to pedal indoors while watching tv"
  "treadmill":
    - "it's icy outside but I want to go for a run"
    - "I want to walk for half an hour indoors"
  "rowing machine":
    - "I want an indoor workout that uses my arms and legs"
    - "I'm training for a rowing race but the river is frozen"
  "punching bag":
    - "I want to practise my boxing combinations"
    - "I'm angry and need to let off some steam by hitting something"
  "boxing gloves":
    - "my knuckles hurt when I hit the heavy bag"
    - "I'm sparring at the boxing gym tonight"
  "foam roller":
    - "my legs are sore and tight after the marathon"
    - "I want to massage the knots out of my back after the gym"
  "fitness tracker":
    - "I want to count how many steps I walk each day"
    - "I'd like to track my heart rate while I run"
  "stopwatch":
    - "I want to time how fast the kids run the race"
    - "I need to time each lap around the track"
  "swim cap":
    - "I don't want to get my hair wet in the pool"
    - "the public pool requires something to cover my hair"
  "surfboard":
    - "the waves are great today and I want to surf"
    - "I'm taking a surfing lesson at the beach"
  "bodyboard":
    - "the kids want to ride the small waves lying down"
    - "I want to catch waves on my belly at the beach"
  "snorkel":
    - "I want to look at the fish on the coral reef"
    - "I'd like to breathe while floating face down in the sea"
  "flippers":
    - "I want to swim faster while diving on the reef"
    - "my legs get tired kicking during the snorkel trip"
  "beach ball":
    - "the kids want to play with something big and light in the pool"
    - "we want an inflatable toy to toss around on the sand"
  "fishing rod":
    - "I want to catch some trout at the lake this weekend"
    - "grandpa wants to go fishing off the pier"
    - "we want to try casting for fish in the river"
  "tackle box":
    - "my hooks and lures are scattered all over the boat"
    - "I need to keep my fishing lures and weights organised"
  "fishing net":
    - "I've got a fish on the line and need to land it"
    - "the kids want to scoop tadpoles out of the pond"
  "bait":
    - "the fish aren't biting on the bare hook"
    - "I need worms to put on my hook"
  "hiking poles":
    - "my knees hurt on the steep downhill trail"
    - "I need support for my steps on the rocky mountain path"
  "climbing rope":
    - "we are going rock climbing and need to belay safely"
    - "I need to abseil down this cliff"
  "carabiner":
    - "I need to clip my harness to the rope"
    - "I want to hang my water bottle and keys on my backpack"
  "hiking compass":
    - "we are lost in the forest and need to know which way is north"
    - "I need to take a bearing to navigate across the moor"
  "guitar":
    - "I want to strum some songs around the campfire"
    - "I'd like to learn to play chords"
  "acoustic guitar":
    - "I want to play unplugged folk songs by the campfire"
    - "I'd like to strum quietly without an amplifier"
  "electric guitar":
    - "I want to play loud rock music through my amp"
    - "my band needs someone to play heavy riffs"
  "piano":
    - "I want to practise my scales on the keys"
    - "my daughter has a recital and needs to practise her sonata"
  "violin":
    - "I want to practise my bowing for the orchestra"
    - "my son plays strings in the school orchestra"
  "drum":
    - "I want to keep the beat for the band"
    - "my son wants to bang out a rhythm"
  "flute":
    - "I need to practise my woodwind piece for the school concert"
    - "I want to play a soft, airy melody"
  "trumpet":
    - "I want to play a loud fanfare for the parade"
    - "I play brass in the marching band"
  "saxophone":
    - "I want to play smooth jazz solos at the club tonight"
    - "I'm practising for the jazz band"
  "ukulele":
    - "I want a small four-stringed instrument to strum on the beach"
    - "I'd like to learn a Hawaiian tune"
  "harmonica":
    - "I want to play the blues with a tiny pocket instrument"
    - "I want to play a tune by blowing on the campfire trip"
  "sheet music":
    - "I need the notes to practise the new piece"
    - "the orchestra needs the score for tonight's concert"
  "music stand":
    - "I need to hold my score at eye level while I play"
    - "my music keeps falling off the chair while I practise"
  "chessboard":
    - "grandpa wants to play a game of chess with me"
    - "I want to practise chess openings"
  "chess pieces":
    - "we found the chessboard but the kings and queens are missing"
    - "we need the pawns and rooks to play a game"
  "board game":
    - "we want something to play together on family game night"
    - "it's raining and the kids are bored indoors"
  "playing cards":
    - "we want to play poker tonight"
    - "grandma wants a game of solitaire"
    - "let's play a round of snap with the kids"
  "dice":
    - "we need something to roll for this board game"
    - "I want to play a game of chance with numbers"
  "puzzle":
    - "I want a quiet thousand-piece challenge for the weekend"
    - "the kids want to fit pieces together on a rainy day"
  "toy":
    - "the kids are bored and want something to play with"
    - "my nephew is visiting and needs something to keep him busy"
  "teddy bear":
    - "my daughter can't fall asleep without something to cuddle"
    - "the little boy is scared of the dark"
  "doll":
    - "my daughter wants to play house and dress someone up"
    - "my niece wants to play pretend with a little figure"
  "action figure":
    - "my son wants to act out his superhero battles"
    - "I want a little superhero figure for his collection"
  "toy car":
    - "my son wants to race little vehicles on the floor"
    - "the toddler loves pushing little vehicles around"
  "building blocks":
    - "the kids want to build a castle out of bricks"
    - "my son wants to construct a spaceship from little bricks"
  "balloon":
    - "we are decorating the room for a birthday party"
    - "the kids want something to blow up and float"
  "party hat":
    - "everyone at the birthday party should wear something fun on their heads"
    - "we are celebrating new year and want festive headwear"
  "confetti":
    - "we want to throw something colourful over the newlyweds"
    - "I want to sprinkle colourful bits when the birthday girl arrives"
  "streamers":
    - "I want to hang colourful paper strips across the room for the party"
    - "the party room needs decorating from the ceiling"
  "gift":
    - "it's my mum's birthday tomorrow and I have nothing for her"
    - "we are visiting friends and want to bring something nice"
    - "I want to surprise my wife on our anniversary"
  "gift bag":
    - "I need a quick way to wrap this present"
    - "the bottle of wine is awkward to wrap in paper"
  "wrapping paper":
    - "I need to wrap these birthday presents"
    - "the present needs covering so it's a surprise"
  "ribbon":
    - "I want to tie a bow around this present"
    - "the bouquet needs something pretty to bind it"
    - "my daughter wants her hair tied up with a bow"
  "pi\u00f1ata":
    - "the kids want to whack a candy-filled figure at the party"
    - "we want something filled with sweets to hit at the birthday"
  "easel":
    - "I need to prop up my canvas while I paint"
    - "I want to display this poster at the front of the room"
  "canvas":
    - "I want to paint a picture in oils"
    - "I need a surface to paint on for my art class"
  "sketchbook":
    - "I want to draw while I sit in the park"
    - "I'd like to practise sketching faces every day"
  "paint palette":
    - "I need to mix blue and yellow paint to get green"
    - "I need somewhere to blend my paints while I work"
  "watercolors":
    - "I want to paint a delicate landscape with water and a brush"
    - "the kids want to do some painting"
  "clay":
    - "I want to sculpt a little figure"
    - "the kids want to mould shapes with their hands"
    - "I'm taking a pottery class tonight"
  "craft scissors":
    - "I want to cut zigzag edges on paper for a scrapbook"
    - "the kids are doing paper crafts and need to cut shapes"
  "dog":
    - "I want a loyal companion to take on walks"
    - "the kids keep asking for a puppy to play fetch with"
  "cat":
    - "I'd like a purring pet to curl up on my lap"
    - "there are mice in the barn and we need a mouser"
  "bird":
    - "I'd love a pet that sings in the morning"
    - "I want a little parakeet that chirps in its cage"
  "fish":
    - "I want a quiet pet that swims in a tank"
    - "my son wants a little pet in a bowl for his room"
  "hamster":
    - "my daughter wants a small furry pet that runs in a wheel"
    - "I want a tiny rodent pet for the kids' room"
  "rabbit":
    - "the kids want a fluffy pet with long ears that eats carrots"
    - "I'd like a bunny for the garden hutch"
  "horse":
    - "I want to go riding across the fields"
    - "my daughter has a riding lesson and needs a mount"
  "cow":
    - "the farm needs fresh milk every morning"
    - "we want an animal that grazes in the pasture and gives milk"
  "dog leash":
    - "I want to take the puppy for a walk in the park"
    - "the dog keeps running off into the road on walks"
  "dog collar":
    - "the puppy needs a name tag in case he gets lost"
    - "I need something around the dog's neck to clip the leash on"
  "dog bed":
    - "the puppy keeps sleeping on our sofa"
    - "our old dog needs somewhere soft to sleep"
  "cat litter box":
    - "the new kitten needs a toilet indoors"
    - "the cat keeps peeing in the corner of the room"
  "cat tree":
    - "the cat keeps scratching the sofa"
    - "our kitten wants to climb and perch up high"
  "pet bowl":
    - "it's time to feed the dog his dinner"
    - "the cat is meowing for her food"
  "water bowl":
    - "the dog is panting and thirsty after the walk"
    - "the cat needs fresh water to drink"
  "pet carrier":
    - "I have to take the cat to the vet"
    - "we are flying with our small dog"
  "dog toy":
    - "the puppy is chewing my shoes"
    - "the dog is bored and wants something to chew and tug"
  "cat toy":
    - "the kitten wants something to chase and pounce on"
    - "the cat is bored and needs something to bat around"
  "birdcage":
    - "we just bought a parakeet and it needs a home"
    - "the canary needs somewhere safe to perch indoors"
  "aquarium":
    - "we bought goldfish and they need somewhere to swim"
    - "I want to keep some tropical fish in the living room"
  "pet brush":
    - "the dog is shedding hair all over the house"
    - "the cat's fur is tangled and matted"
  "poop bags":
    - "I need to pick up after the dog on our walk"
    - "the dog just did its business on the neighbour's lawn"
  "baby bottle":
    - "the baby is hungry and I need to feed her formula"
    - "I pumped breast milk and my husband will do the night feed"
  "pacifier":
    - "the baby won't stop crying and needs something to suck on"
    - "my newborn needs soothing to fall asleep"
  "diaper":
    - "the baby is wet and needs changing"
    - "my toddler just pooped and needs a fresh one"
  "diaper bag":
    - "I'm going out with the baby and need to pack her things"
    - "I need to carry wipes, bottles and changes for the baby"
  "baby monitor":
    - "I want to hear the baby wake up while I'm downstairs"
    - "I need to keep an ear on the sleeping baby from the garden"
  "baby carrier":
    - "I want to carry the baby close while I walk and keep my hands free"
    - "the trail is too rough for wheels, so I'll wear the baby"
  "bib":
    - "the baby is making a mess with food all over her clothes"
    - "my toddler always drools and spills on his shirt"
  "rattle":
    - "the baby is fussy and needs something that shakes and jingles"
    - "I want to amuse my infant with a noisy little toy"
  "teether":
    - "my baby's gums hurt because a tooth is coming through"
    - "the baby is cutting teeth and chewing everything"
  "pipe":
    - "water has to flow from the well across the yard to the house"
    - "we need a line to carry gas from the meter to the stove"
    - "I am running a new water supply line under the kitchen floor"
  "valve":
    - "I need to shut off the water supply before fixing the leak"
    - "the steam flow in this line has to be turned down"
    - "how do I stop the gas flowing to the heater"
  "barrel":
    - "I want to collect rainwater from the roof for the garden"
    - "where can we store all this cider while it ferments"
    - "the warehouse needs something large and round to hold liquid goods"
  "oil drum":
    - "we need to store two hundred litres of engine oil in the shed"
    - "where do we keep the waste oil from the workshop"
    - "the generator fuel has to be stored in bulk on site"
  "gas cylinder":
    - "the welding torch needs a supply of compressed gas"
    - "we have to store pressurised oxygen safely in the workshop"
    - "the camping stove has run out of gas"
  "propane tank":
    - "the barbecue grill has run out of fuel halfway through cooking"
    - "the patio heater needs refilling before the party tonight"
    - "we need fuel for the gas grill on our camping trip"
  "fuel can":
    - "the lawnmower ran out of petrol in the middle of the lawn"
    - "our car is out of petrol on the side of the road"
    - "I need to carry petrol home from the station for the chainsaw"
  "pallet rack":
    - "these pallets of goods have to be stored high in the warehouse"
    - "the forklift needs somewhere to put the loaded pallets"
    - "we are running out of floor space for our stock pallets"
  "shelving unit":
    - "I need somewhere to put all these books and files off the floor"
    - "the garage is cluttered and everything should be stored on shelves"
    - "the stockroom needs more places to stack products"
  "conveyor belt":
    - "the parcels have to move along the production line automatically"
    - "workers are tired of carrying each item down the line by hand"
    - "the luggage needs to travel from check-in to the plane"
  "control panel":
    - "how do I start and adjust this machine"
    - "I need to change the settings on the factory equipment"
    - "the operator has to switch the machine to automatic mode"
  "fuse box":
    - "the power went out in half the house after the kettle tripped"
    - "I need to switch off the electricity before fixing the light socket"
    - "a circuit tripped and the kitchen has no power"
  "electrical box":
    - "where do the wires for this wall switch come together"
    - "the electrician needs to reach the wiring behind the outlet"
    - "these loose wire connections should be housed safely"
  "water heater":
    - "there is no hot water coming out in the house"
    - "my morning wash was freezing cold today"
    - "we need hot water for washing dishes and bathing"
  "boiler":
    - "the radiators in the building are all cold this morning"
    - "the central heating has stopped working in the flat"
    - "the whole building has no heating or hot water"
  "pump":
    - "the flooded basement needs the water moved out quickly"
    - "we have to get water up from the well to the house"
    - "the garden pond water should circulate through the filter"
  "tank":
    - "we need a large store of drinking water for the farm"
    - "where is the fuel for the generator kept"
    - "the village needs to keep a reserve of water for dry months"
  "cooling tower":
    - "the power plant water gets too hot and needs cooling down"
    - "the factory has to cool its process water before reusing it"
  "crane":
    - "these heavy steel loads have to be lifted to the top of the tower"
    - "the cargo must be hoisted off the ship onto the dock"
    - "the load is far too heavy to lift up there by hand"
  "scaffolding":
    - "the painters need to work safely on the upper floor outside"
    - "we have to reach the roof gutters to repair the facade"
    - "the builders need a platform along the high wall"
  "concrete mixer":
    - "we need to mix a lot of concrete for the foundation"
    - "mixing cement and gravel by shovel takes forever"
    - "the new driveway needs fresh concrete poured today"
  "cement bag":
    - "I need to make mortar to build the garden wall"
    - "we are pouring a concrete base for the garden shed"
    - "the crack in the wall needs filling with fresh mortar"
  "brick":
    - "one block is missing from the garden wall"
    - "I need something heavy and solid to prop the door open"
    - "the barbecue wall needs one more clay block on top"
  "bricks":
    - "we want to build a low wall around the flower bed"
    - "the builders are starting to lay the walls of the extension"
    - "I am building an outdoor pizza oven in the garden"
  "plank":
    - "I need a board of wood to build a bookshelf"
    - "we need something flat to bridge this muddy ditch"
    - "the treehouse floor needs a few more boards"
  "steel beam":
    - "the roof of the new building needs a strong support"
    - "we are knocking through a wall and need something to hold up the floor above"
    - "the structure needs a heavy metal support across the opening"
  "tarp":
    - "the firewood pile will get soaked in the rain tonight"
    - "we need to cover the roof hole until it is repaired"
    - "I want a waterproof sheet over the tent and the gear"
  "sandbag":
    - "the river is rising and water will flood into our doorway"
    - "we need to hold back flood water from the house"
    - "something heavy should weigh down the tent base in the wind"
  "manhole cover":
    - "there is an open hole into the sewer in the road"
    - "the workers need to close the access shaft to the sewer"
  "drain":
    - "the water in the sink is not going away"
    - "rainwater keeps pooling on the patio after a storm"
    - "where does the dirty water from the floor run off"
  "container":
    - "we need to ship all our goods overseas by sea"
    - "the cargo has to be loaded onto the freight ship"
    - "I want somewhere to store all the goods safely on site"
  "dumpster":
    - "we have loads of rubbish from renovating the kitchen"
    - "where do we throw away all this building debris"
    - "the house clearance left a mountain of junk"
  "antenna":
    - "the television reception is fuzzy and keeps dropping"
    - "the radio cannot pick up any stations out here"
    - "we need to receive broadcast signals in the cabin"
  "solar panel":
    - "I want to make our own electricity from sunlight"
    - "the cabin has no power grid but plenty of sun"
    - "we want to cut our electricity bill with clean energy from the roof"
  "satellite dish":
    - "we want to watch satellite television channels at home"
    - "the house is too remote for cable TV"
  "wind turbine":
    - "the farm could make its own electricity from the wind"
    - "we want clean power on this windy hill"
  "streetlight pole":
    - "the street is completely dark at night"
    - "what holds up the lamp above the road"
  "signpost":
    - "which way is it to the town centre"
    - "we are lost at the crossroads and need directions"
    - "the hikers are not sure which trail leads to the lake"
  "billboard":
    - "we want to advertise our new shop to drivers on the highway"
    - "the company needs a huge advert that everyone passing will see"
  "vending machine":
    - "I am hungry and want a snack in the station"
    - "I need a cold drink at the hospital late at night"
    - "there is no shop open but I want a chocolate bar"
  "water cooler":
    - "I am thirsty at the office and want a cup of cold water"
    - "where can I refill my bottle with chilled drinking water"
    - "visitors in the waiting room would like some water"
  "atm":
    - "I need to withdraw some cash for the taxi"
    - "the market stall only takes cash and my wallet is empty"
    - "I have to take money out of my account right now"
  "payphone":
    - "my mobile battery is dead and I need to make a call"
    - "I lost my phone and need to call home from the street"
  "bus stop":
    - "where do I wait for the number twelve bus"
    - "I want to catch a bus into town"
  "bicycle rack":
    - "where can I park and lock my bike outside the office"
    - "the kids need somewhere to leave their bicycles at school"
  "railing":
    - "my grandmother needs something to hold on to going down the stairs"
    - "I feel unsteady on the steep steps"
    - "the balcony edge is dangerous for the children"
  "pillar":
    - "what holds up the roof of this big hall"
    - "the ceiling needs support in the middle of the room"
  "box":
    - "we are moving house and need to pack up the books"
    - "I need something sturdy to pack these dishes for storage"
    - "where can I put all the old toys in the attic"
  "package":
    - "did my online order arrive at the door today"
    - "the courier delivered something for me this morning"
    - "I am waiting for a delivery from the post office"
  "plastic bag":
    - "I need to carry the shopping home from the corner store"
    - "the wet swimsuit should go in something waterproof"
    - "I want to wrap up the dog poop on our walk"
  "paper bag":
    - "I want to pack my son a lunch for school"
    - "the groceries need carrying home without plastic"
    - "let's let the avocados ripen wrapped up on the counter"
  "basket":
    - "I am going out to pick apples in the orchard"
    - "we need something to carry the picnic food to the park"
    - "the clean laundry has to be carried upstairs"
  "wicker basket":
    - "I want a pretty woven hamper for the picnic"
    - "the bread rolls should be served in something rustic on the table"
    - "we need a woven holder to store the blankets in the living room"
  "jar":
    - "I want to store the homemade jam"
    - "the leftover sauce needs a lidded holder in the fridge"
    - "where can I keep the dried beans sealed"
  "glass jar":
    - "I am making pickles and need to preserve them"
    - "the honey should be kept in something airtight and see-through"
    - "we want to bottle the homemade marmalade"
  "bottle":
    - "I need something to carry my drink on the hike"
    - "the homemade lemonade needs to be poured into something with a cap"
    - "I want to take some wine to the dinner party"
  "plastic bottle":
    - "I need water to take along on my run"
    - "the kids need a light drink container for the school trip"
    - "I want something unbreakable to carry juice to the beach"
  "can":
    - "I want a fizzy soda from the fridge"
    - "we need tinned tomatoes for the pasta sauce"
    - "the cat food comes in a sealed metal tin"
  "spray can":
    - "I want to paint graffiti on this old fence"
    - "the bike frame needs a quick coat of spray paint"
    - "I need to touch up the scratch on the car with paint"
  "bag":
    - "I need something to carry my things to work"
    - "what can I put my gym clothes in"
    - "I have too much to carry in my hands"
  "sack":
    - "we need to haul fifty kilos of potatoes from the farm"
    - "all these fallen leaves have to be collected and carried off"
    - "the flour has to be stored in bulk in the bakery"
  "pouch":
    - "I need somewhere small to keep my coins"
    - "where can I put my earbuds so they don't get lost"
    - "the little charging cables keep getting tangled in my backpack"
  "case":
    - "my glasses keep getting scratched in my pocket"
    - "I need to protect my violin when travelling"
    - "the camera needs a protective cover for the trip"
  "lunch bag":
    - "I want to take my sandwiches and fruit to the office"
    - "my daughter needs her packed lunch for school"
  "cooler bag":
    - "we are going to the beach and want the drinks to stay cold"
    - "the picnic food will spoil in the heat without keeping it chilled"
    - "I need to bring frozen food home from the shop on a hot day"
  "storage bin":
    - "the winter clothes need storing under the bed with a lid on"
    - "the kids' toys are all over the floor"
    - "I want to keep the garage tools dust-free in a lidded tub"
  "laundry bag":
    - "where do I put my dirty clothes while I travel"
    - "the dirty washing has to be carried to the laundromat"
    - "the students need to collect their dirty clothes in the dorm"
  "mousetrap":
    - "there is a mouse in the kitchen eating our food"
    - "I saw mouse droppings behind the fridge"
    - "something small is nibbling the cereal packets at night"
  "fly swatter":
    - "a fly keeps buzzing around my head"
    - "there is a wasp on the window and I want to kill it"
    - "these flies are landing on the food at the barbecue"
  "insect spray":
    - "the mosquitoes are biting me on the patio"
    - "I don't want to get bitten by bugs on our hike"
    - "there is a nest of cockroaches behind the cooker"
  "mosquito net":
    - "the mosquitoes keep biting me while I sleep"
    - "our baby's crib needs protection from mosquitoes at night"
    - "we are camping in the tropics and need to sleep safely"
  "ant trap":
    - "there are ants marching across the kitchen counter"
    - "a line of ants is coming in under the door"
  "rat trap":
    - "a big rat is living in the shed"
    - "rats are getting into the chicken feed"
    - "I heard a rat scratching in the basement"
  "air freshener":
    - "the bathroom smells bad after use"
    - "the car smells of old food and wet dog"
    - "guests are coming and the flat smells stale"
  "incense":
    - "I want a calming scent while I meditate"
    - "I want to burn something fragrant at the shrine"
    - "the room needs a smoky sweet fragrance for the ritual"
  "essential oil diffuser":
    - "I want the bedroom to smell of lavender to help me sleep"
    - "the office would feel nicer with a gentle eucalyptus scent"
    - "I'd like a relaxing aroma misting into the air"
  "sewing basket":
    - "I need needles and thread to fix a loose button"
    - "where are all my sewing supplies kept together"
    - "the hem on my trousers came undone"
  "shoe box":
    - "I need a small lidded cardboard holder for my old photos"
    - "my son needs something to build a diorama in for school"
    - "where can I store my new pair of heels"
  "tissue paper":
    - "I want to wrap this gift nicely in something thin and soft"
    - "the glass ornaments need wrapping before packing"
    - "the gift bag looks empty and needs some filler paper"
  "bubble wrap":
    - "these wine glasses might break in the move"
    - "I need to protect this fragile vase when I mail it"
    - "the laptop needs cushioned padding before I ship it"
  "packing tape":
    - "everything is packed for the move and needs sealing shut"
    - "the parcel has to be closed up before posting"
    - "the cardboard flaps won't stay closed"
  "string":
    - "I need to tie up this bundle of newspapers"
    - "the tomato plants need to be tied to their stakes"
    - "I want to hang a label on this present with a cord"
  "pillowcase":
    - "the pillow is bare and needs a fresh cover"
    - "I am changing the bedding for the guests"
    - "my pillow got stained and needs a clean cover"
  "ice cube tray":
    - "we need ice for the drinks at the party tonight"
    - "I want to freeze some water into ice for my lemonade"
    - "I'd like to freeze baby food in small portions"
  "hot tub":
    - "I want to relax in warm bubbling water after skiing"
    - "my sore back would feel better soaking in hot jets outdoors"
    - "we want to unwind together in the garden with warm water"
  "bathtub":
    - "I want a long hot soak to relax my muscles"
    - "the baby needs washing in warm water tonight"
    - "my feet are aching and I'd like to lie in warm water"
  "shower":
    - "I am sweaty after the gym and need to rinse off"
    - "I need a quick wash before work this morning"
    - "there is sand all over me after the beach"
  "toilet":
    - "I really need to pee right now"
    - "my little boy has to go to the loo urgently"
    - "where is the restroom in this house"
  "bidet":
    - "I'd like to rinse myself clean with water after the loo"
    - "paper alone doesn't leave me feeling clean down there"
  "sink faucet":
    - "I need running water to wash my hands"
    - "the kettle needs filling with water from the kitchen sink"
    - "the sink is dry and I need to rinse the vegetables"
  "kitchen cabinet":
    - "where do we keep the plates and glasses"
    - "the groceries need to be put away in the kitchen"
    - "I need somewhere out of sight for the pots and pans"
  "spice jar":
    - "the curry needs a pinch of cumin"
    - "I need some paprika for the goulash"
    - "where is the cinnamon for the apple pie"
  "cookie jar":
    - "the homemade biscuits will go stale if left out"
    - "the kids want a sweet treat after school"
    - "where do we keep the cookies on the counter"
  "bread box":
    - "the loaf keeps going stale on the counter"
    - "I want to keep the bread fresh for a few days"
  "cake stand":
    - "I want to display the birthday cake on the table"
    - "the wedding cake needs to be presented nicely"
    - "we are serving cupcakes at afternoon tea"
  "ice bucket":
    - "the champagne needs to stay chilled on the table"
    - "guests want ice for their drinks all evening"
    - "the ice cubes will melt before the party starts"
  "cocktail shaker":
    - "I want to make martinis for our guests"
    - "I'm mixing margaritas with ice for the party"
    - "the mojito ingredients need a good shake with ice"
  "wine rack":
    - "we have a dozen bottles of wine to store"
    - "the wine bottles are rolling around in the cupboard"
  "beer cooler":
    - "the beers need to stay cold at the barbecue"
    - "we are watching the game and want chilled beer"
  "punch bowl":
    - "we are serving a fruity drink for everyone at the party"
    - "I need a big bowl for the Christmas eggnog for twenty guests"
  "serving bowl":
    - "the salad needs to go on the dinner table"
    - "we need something big for the mashed potatoes at dinner"
    - "the pasta should be passed around the table family style"
  "gravy boat":
    - "the gravy needs to be poured at the table over the roast"
    - "where do I put the sauce for Sunday lunch"
  "butter dish":
    - "the butter should sit on the table for breakfast toast"
    - "I want to keep the butter soft and covered on the counter"
  "egg carton":
    - "the eggs might crack rolling around in the shopping bag"
    - "I need to store the dozen eggs safely in the fridge"
  "pizza cutter":
    - "the pizza needs slicing into eight pieces"
    - "I want to cut the pizza without dragging off the toppings"
    - "the rolled pastry dough needs cutting into strips"
  "garlic press":
    - "I need to crush some garlic cloves for the sauce"
    - "mincing garlic with a knife makes my fingers smell"
  "nutcracker":
    - "I can't crack open these walnuts"
    - "the hazelnut shells are too hard to open by hand"
    - "we have a bowl of whole nuts at Christmas"
  "potato masher":
    - "I am making mashed potatoes for dinner"
    - "the boiled potatoes need to be mashed"
    - "I want to mash avocados for guacamole"
  "meat thermometer":
    - "I'm not sure if the chicken is cooked through"
    - "is the turkey done inside yet"
    - "I want the steak medium rare, not overdone"
  "mortar and pestle":
    - "I need to grind these spices by hand"
    - "the peppercorns need crushing for the steak"
    - "I want to make fresh pesto the traditional way"
  "salad spinner":
    - "the washed lettuce is dripping wet"
    - "I need to dry the salad leaves before dressing them"
  "funnel":
    - "I need to pour oil into the narrow opening without spilling"
    - "the olive oil has to go into that small bottle"
    - "I'm topping up the car's coolant through a small opening"
  "baster":
    - "the roast turkey needs its juices spooned over it"
    - "I want to keep the roasting chicken moist in the oven"
  "egg timer":
    - "I want soft-boiled eggs exactly four minutes"
    - "I keep forgetting how long the eggs have been boiling"
  "dustbin lid":
    - "the foxes keep getting into the rubbish bin"
    - "the bin outside smells and needs covering"
  "napkin holder":
    - "the paper napkins keep blowing off the table"
    - "I want the serviettes tidy in the middle of the table"
  "paper plates":
    - "we have a picnic and don't want to wash dishes"
    - "there are thirty kids at the birthday party"
    - "we need throwaway plates for the barbecue"
  "plastic cups":
    - "we need disposable drinking cups for the party guests"
    - "the kids' party needs something unbreakable to drink from"
    - "we are handing out water at the charity run"
  "drinking straw":
    - "my daughter wants to sip her milkshake"
    - "grandpa can't lift the glass to drink while lying in bed"
    - "I don't want lipstick marks on the glass when I sip"
  "thermometer gun":
    - "I want to check the baby's temperature without waking her"
    - "how hot is the frying pan surface right now"
    - "visitors' temperatures must be checked at the entrance without touching"
  "pulse oximeter":
    - "I want to check my blood oxygen level"
    - "grandma is short of breath and we should check her oxygen"
    - "the doctor asked me to monitor my pulse and oxygen at home"
  "pill organizer":
    - "grandpa keeps forgetting whether he took his morning pills"
    - "I need to sort my tablets for each day of the week"
    - "my mother takes five medicines and mixes them up"
  "sling":
    - "I broke my wrist and need to keep the arm supported"
    - "my son sprained his elbow and it hurts to let it hang"
    - "after shoulder surgery I have to rest the arm against my chest"
  "splint":
    - "I think his finger is broken and it needs to be kept still"
    - "the hiker's leg may be fractured, we must immobilise it"
    - "her wrist is badly injured and shouldn't move until the hospital"
  "stretcher":
    - "the injured man can't walk and must be carried to the ambulance"
    - "we need to move the unconscious climber down the mountain"
    - "she may have a spinal injury so carry her lying flat"
  "defibrillator":
    - "he collapsed and his heart has stopped"
    - "someone is in cardiac arrest in the office"
    - "she has no pulse and isn't breathing"
  "oxygen tank":
    - "grandpa has lung disease and struggles to breathe"
    - "the patient needs extra oxygen on the way to hospital"
    - "my mother needs supplemental oxygen when she goes out"
  "hearing aid":
    - "grandma can't hear what we are saying"
    - "my dad keeps turning the TV up because he is hard of hearing"
    - "I can't follow the conversation in noisy rooms anymore"
  "dentures":
    - "grandpa can't chew his food without his false teeth"
    - "my grandmother wants to put her teeth in before guests arrive"
  "cotton pads":
    - "I need to take off my makeup before bed"
    - "I want to apply toner to my face"
    - "I need to remove my old nail varnish"
  "nail polish":
    - "I want to paint my nails red for the party"
    - "my toenails need a fresh coat of colour for summer sandals"
    - "my daughter wants glittery colour on her fingernails"
  "hair gel":
    - "I want my hair spiked up for the concert"
    - "my fringe keeps flopping and needs to stay slicked back"
    - "my son wants a slick wet-look hairstyle"
  "hair spray":
    - "my updo needs to stay in place all night"
    - "the wind will ruin my curls at the wedding"
    - "I want my hairstyle to hold firm all day"
  "bath bomb":
    - "I want the bathwater to fizz and smell of lavender"
    - "I'd like a colourful scented soak to pamper myself"
  "rubber duck":
    - "my toddler wants a toy to play with at bath time"
    - "the baby cries in the bath unless something floats beside her"
  "shower cap":
    - "I don't want to get my hair wet while washing"
    - "I just had my hair done and need to keep it dry"
  "towel rack":
    - "where do I hang the wet towels to dry"
    - "the damp towels are lying on the bathroom floor"
  "toilet seat":
    - "the loo is too cold to sit on"
    - "the lid in the bathroom is cracked and needs replacing"
  "laundry sink":
    - "I need to hand wash this delicate sweater"
    - "the muddy football kit needs soaking before the machine"
    - "I have to rinse out paint brushes in the utility room"
  "storage shelf":
    - "the boxes in the basement need to go up off the floor"
    - "I need somewhere to keep the tins and jars in the pantry"
    - "the garage is full of stuff that should be stacked neatly"
  "coat hook":
    - "where do I hang my coat when I come in"
    - "guests' jackets are piling up on the chair"
  "umbrella stand":
    - "my wet umbrella is dripping all over the hall floor"
    - "where do guests leave their umbrellas by the door"
  "key holder":
    - "I keep losing my house keys"
    - "we need a spot by the door to hang the car keys"
  "letter tray":
    - "the mail keeps piling up messily on my desk"
    - "I need to sort incoming papers and invoices at the office"
  "wall calendar":
    - "what date is the dentist appointment next month"
    - "the family needs to see everyone's plans for the month"
    - "I want to mark the birthdays on the kitchen wall"
  "desk fan":
    - "it's stuffy at my desk and I am sweating"
    - "the office is hot and I need a breeze while I work"
  "office desk":
    - "I need somewhere to put my computer and work all day"
    - "the new employee needs a place to work"
  "conference table":
    - "twelve of us need to sit together for the board meeting"
    - "where can the team gather to discuss the project"
  "water pitcher":
    - "the dinner guests need water refilled in their glasses"
    - "I want to pour water for everyone at the table"
  "coffee cup":
    - "I want to drink my coffee"
    - "I need something to take my latte on the go"
    - "the guests would like their espresso"
  "coffee beans":
    - "I want to grind fresh coffee for the espresso machine"
    - "we have run out of coffee for the grinder"
  "tea bags":
    - "I want a cup of tea"
    - "the guests would like some chamomile before bed"
    - "I feel cold and would love a hot cuppa"
  "sugar cubes":
    - "I like my tea a little sweeter"
    - "the guest takes two lumps with her coffee"
  "sleep mask":
    - "the room is too bright for me to fall asleep"
    - "I want to sleep on the plane with the cabin lights on"
    - "the streetlight shines through the curtains all night"
  "travel adapter":
    - "my charger plug doesn't fit the sockets in this country"
    - "I'm travelling abroad and need to charge my phone"
    - "the hotel wall outlets are a different shape"
  "rain poncho":
    - "it's pouring at the festival and I want to stay dry"
    - "I need something light and waterproof to throw over me on the hike"
    - "the kids will get soaked at the theme park in the rain"
  "hand warmers":
    - "my hands are freezing at the football match"
    - "my fingers are numb from the cold while skiing"
    - "I need something hot in my pockets for a winter walk"
  "fairy lights":
    - "I want to decorate the Christmas tree with twinkly lights"
    - "the garden party needs some cosy glowing lights"
    - "the bedroom would look magical with little lights along the wall"
  "prayer mat":
    - "it's time for my prayers and I need a clean place to kneel"
    - "I need to pray at the office during my lunch break"
